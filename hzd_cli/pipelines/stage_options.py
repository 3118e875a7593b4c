"""A stage's options as ``hzd run`` and ``hzd sweep`` handle them.

Both resolve a stage's section (or a sweep's option set) into the stage's configuration
dataclass, refuse the options they set themselves, hash the files the options name and
save the options as YAML; these are the functions they share, so that a run and a sweep
agree on which files a stage reads and on how its options are written.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError
from hzd_cli.io.config import as_dict
from hzd_cli.io.robot_library import robot_yaml_path


def input_files(config: Any, written: tuple[str, ...] = ()) -> list[Path]:
    """The files a stage's config names that it reads: its path options (and ``robot``) but ``written``.

    A robot given by name or file counts with every file of its folder (its YAML, URDF and meshes).
    """
    hints = typing.get_type_hints(type(config))
    paths = {Path, Path | None, list[Path]}
    files: list[Path] = []
    for f in dataclasses.fields(config):
        value = getattr(config, f.name)
        if f.name in written or value is None or not (hints[f.name] in paths or f.name == "robot"):
            continue
        if f.name == "robot":
            files += sorted(p for p in robot_yaml_path(value).parent.iterdir() if p.is_file())
        else:
            files += [Path(v) for v in value] if isinstance(value, list) else [Path(value)]
    return files


def reject_reserved(values: Mapping[str, Any], reasons: Mapping[str, str], file: Path, prefix: str) -> None:
    """A ConfigError for the first key of ``values`` that the pipeline sets itself (a key of ``reasons``).

    Args:
        values: Options as the YAML gives them (dashes or underscores).
        reasons: Option name (underscores) -> why the pipeline sets it; the error's message.
        file: The YAML file, for the error.
        prefix: Key prefix of ``values`` in the YAML (``"simulate."``).
    """
    for key in values:
        reason = reasons.get(str(key).replace("-", "_"))
        if reason:
            raise ConfigError(reason, file=file, key=f"{prefix}{key}")


def plain(values: Mapping[str, Any]) -> dict[str, Any]:
    """Options as YAML- and JSON-safe values: paths, also in lists, as strings."""
    return {k: [str(x) if isinstance(x, Path) else x for x in v] if isinstance(v, list)
            else str(v) if isinstance(v, Path) else v for k, v in values.items()}


def plain_config(config: Any) -> dict[str, Any]:
    """A resolved stage config as its YAML section: dashed keys, plain values (:func:`plain`)."""
    return plain(as_dict(config))
