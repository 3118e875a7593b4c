"""The paths of a stage's options checked before any work: inputs are what they claim, outputs can be
written and never replace an input.

:func:`check_paths` is called by every command (``hzd_cli/cli/command.py``, ``hzd run``'s
plan, ``hzd sweep``'s plan) with the resolved configuration. The options are told apart
by name: ``output`` and ``video`` are written (and prepare-data's ``artifact``), every
other path option (and a ``robot`` or ``markers`` string naming an existing file) is read:
text inputs must be UTF-8, artifacts intact.
A stage whose section is in :data:`FOLDER_SECTIONS` writes a folder at ``output``.
Every error is a :class:`~hzd_cli.errors.ConfigError` naming the option and the path.
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError
from hzd_cli.io.strict_yaml import read_text

#: Options that name a file the stage writes (in every section, and in some sections only).
OUTPUT_OPTIONS = ("output", "video")
SECTION_OUTPUTS = {"prepare-data": ("artifact",)}

#: Sections whose ``output`` is a folder (figures, robot files, reports, library picks, runs).
FOLDER_SECTIONS = frozenset({"figures", "robot", "reproduce", "library", "run"})

#: String options that may name an input file instead of a built-in name.
FILE_OR_NAME_OPTIONS = ("robot", "markers")

#: Suffixes of the text formats hzd reads (checked to be UTF-8 text before any work).
TEXT_SUFFIXES = frozenset({".csv", ".txt", ".trc", ".mot", ".sto", ".yaml", ".yml", ".urdf", ".forces"})

#: Suffixes of hzd's artifacts (verified, :func:`~hzd_cli.io.artifact.read_artifact`, before any work).
HDF5_SUFFIXES = frozenset({".h5", ".hdf5"})

#: Longest file name and path the file systems hzd runs on accept [bytes].
NAME_MAX, PATH_MAX = 255, 4095


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def _written(section: str) -> tuple[str, ...]:
    return OUTPUT_OPTIONS + SECTION_OUTPUTS.get(section, ())


def inputs_of(config: Any, section: str) -> list[tuple[str, Path]]:
    """(option, path) of every file the configuration names that the stage reads."""
    found: list[tuple[str, Path]] = []
    for fld in dataclasses.fields(config):
        value = getattr(config, fld.name)
        if fld.name in _written(section) or value is None:
            continue
        values = value if isinstance(value, list) else [value]
        for v in values:
            if isinstance(v, Path) or (fld.name in FILE_OR_NAME_OPTIONS and isinstance(v, str) and Path(v).is_file()):
                found.append((_flag(fld.name), Path(v)))
    return found


def outputs_of(config: Any, section: str) -> list[tuple[str, Path]]:
    """(option, path) of every file the configuration names that the stage writes, derived ones included:
    the artifact beside a CSV or YAML export (``format``), the artifact beside a subject file (``artifact``)."""
    names = {f.name for f in dataclasses.fields(config)}
    found = [(_flag(n), Path(getattr(config, n))) for n in _written(section)
             if n in names and getattr(config, n) is not None]
    output = getattr(config, "output", None)
    if output is not None and getattr(config, "format", "h5") != "h5":
        found.append(("--output (its artifact, the file with suffix .h5)", Path(output).with_suffix(".h5")))
    if output is not None and "artifact" in _written(section) and config.artifact is None:
        found.append(("--artifact (default)", Path(output).with_name(f"{Path(output).stem}.prepare-data.h5")))
    return found


def check_input(key: str, path: Path) -> None:
    """An input must not be a folder; an existing text-format input must be UTF-8 text, an existing
    HDF5 input an intact hzd artifact (checked even where the stage would not read it)."""
    if path.is_dir():
        raise ConfigError(f"{path} is a folder, expected a file", key=key)
    if path.is_file() and path.suffix.lower() in TEXT_SUFFIXES:
        read_text(path, f"{path.suffix.lstrip('.').upper()} file")
    if path.is_file() and path.suffix.lower() in HDF5_SUFFIXES:
        from hzd_cli.io.artifact import read_artifact  # h5py only when an artifact is given: fast --help

        with read_artifact(path):
            pass


def check_writable(key: str, path: Path, folder: bool) -> None:
    """``path`` can be created (or replaced) as a file, or as a folder when ``folder``."""
    if any(len(part.encode()) > NAME_MAX for part in path.parts) or len(str(path.absolute()).encode()) > PATH_MAX:
        raise ConfigError(f"the path is too long (names up to {NAME_MAX} bytes, paths up to {PATH_MAX}): "
                          f"{str(path)[:80]}...", key=key)
    if path.exists():
        if folder and not path.is_dir():
            raise ConfigError(f"{path} is a file, expected a folder", key=key)
        if not folder and path.is_dir():
            raise ConfigError(f"{path} is a folder, expected a file", key=key)
        if not os.access(path, os.W_OK):
            raise ConfigError(f"{path} cannot be written (no permission or a read-only file system)", key=key)
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ConfigError(f"{parent} is a file, so it cannot hold {path}", key=key)
    try:  # os.access says yes to root even where nothing can be created (/sys, /proc): try it
        with tempfile.NamedTemporaryFile(dir=parent, prefix=".hzd-write-check-"):
            pass
    except OSError as error:
        raise ConfigError(f"cannot write into {parent} ({error.strerror or error})", key=key) from None


def same_file(a: Path, b: Path) -> bool:
    """Whether two paths name one file (the same file where both exist, else the same resolved path)."""
    if a.exists() and b.exists():
        return os.path.samefile(a, b)
    return a.resolve() == b.resolve()


def check_paths(config: Any, section: str, extra_inputs: Iterable[tuple[str, Path]] = (),
                not_yet_written: Iterable[str] = ()) -> None:
    """Check every path of a resolved configuration before the stage runs.

    Args:
        config: A stage's configuration dataclass instance.
        section: Its YAML section (``output`` is a folder for :data:`FOLDER_SECTIONS`).
        extra_inputs: More (option, path) the command reads, e.g. ``("--config", file)``.
        not_yet_written: Input options (underscores) an earlier stage of the same run writes: their
            files are not checked as inputs (an old one is replaced before this stage reads it).

    Raises:
        ConfigError: an input is a folder or not the text it claims; an output is a folder (or a file where a
            folder goes), too long, unwritable, one of the inputs, or the same file as another output.
    """
    inputs = inputs_of(config, section) + list(extra_inputs)
    outputs = outputs_of(config, section)
    pending = {_flag(name) for name in not_yet_written}
    for key, path in inputs:
        if key not in pending:
            check_input(key, path)
    for index, (key, path) in enumerate(outputs):
        folder = section in FOLDER_SECTIONS and key == "--output"
        check_writable(key, path, folder)
        for in_key, in_path in inputs:
            if same_file(path, in_path):
                raise ConfigError(f"{path} is also the input {in_key}; hzd never writes over its input, "
                                  "choose another file", key=key)
        for other_key, other in outputs[:index]:
            if same_file(path, other):
                raise ConfigError(f"{path} is also written as {other_key}; choose another file", key=key)
