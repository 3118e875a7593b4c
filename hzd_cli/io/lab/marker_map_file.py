"""Marker-map files: the presets shipped in ``marker_maps/*.yaml`` beside this module, or a lab's YAML file.

The mapping a file holds is checked and turned into a :class:`~hzd_cli.human.marker_map.MarkerMap`
by :func:`~hzd_cli.human.marker_map.parse_marker_map` (the keys are documented there and in
docs/formats.md). Every problem is a :class:`~hzd_cli.errors.ConfigError` naming the file and the key.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import yaml

from hzd_cli.errors import ConfigError
from hzd_cli.human.marker_map import MarkerMap, parse_marker_map


def preset_names() -> list[str]:
    """Names of the shipped presets."""
    folder = resources.files("hzd_cli.io.lab") / "marker_maps"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_marker_map(spec: str | Path) -> MarkerMap:
    """A preset by name, or a YAML file by path.

    Raises:
        ConfigError: unknown preset, unreadable file, or a key that is wrong.
    """
    text = str(spec)
    if text in preset_names():
        body = (resources.files("hzd_cli.io.lab") / "marker_maps" / f"{text}.yaml").read_text()
        return parse_marker_map(yaml.safe_load(body), name=text, source=f"preset {text}")
    path = Path(text)
    if not path.is_file():
        raise ConfigError(f"{text!r} is neither a marker-map file nor a preset", key="--markers",
                          hint=f"presets: {', '.join(preset_names())}; or give a YAML file (docs/formats.md)")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ConfigError(f"not valid YAML ({error})", file=path) from error
    return parse_marker_map(data, name=path.stem, source=str(path), file=path)
