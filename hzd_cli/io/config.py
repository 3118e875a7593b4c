"""Typed stage configuration: one dataclass per command, from YAML and flags.

A stage's options are the fields of a dataclass declared with :func:`setting`. They
can come from a YAML file (the section named after the stage, e.g. ``fit-human:``,
or a flat mapping) and from command-line flags; flags win over the file, the file
wins over the defaults. Unknown keys, values of the wrong type and numbers outside
the option's declared range (:data:`~hzd_cli.io.option_ranges.RANGES`, the same for
every command, file and flag; NaN and infinity never) are errors that name the file
and the key. YAML is read strictly (:mod:`hzd_cli.io.strict_yaml`: safe, UTF-8, no
key twice, no alias bombs).
"""

from __future__ import annotations

import dataclasses
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

from hzd_cli.errors import ConfigError
from hzd_cli.io.option_ranges import ASSIGNMENT_RANGES, RANGES, assigned_number
from hzd_cli.io.strict_yaml import parse_yaml, read_text, shown

#: Section names a YAML configuration may hold, one per stage (``hzd run`` uses all).
STAGE_SECTIONS = ("prepare-data", "fit-human", "robot", "optimize-phzd", "simulate",
                  "stability", "export-trajectory", "validate", "figures", "run", "sweep", "reproduce", "slip", "library")

T = TypeVar("T")
_MISSING = dataclasses.MISSING


def setting(default: Any = _MISSING, help: str = "", *, choices: tuple[str, ...] | None = None,
            positional: bool = False, short: str | None = None, metavar: str | None = None) -> Any:
    """Declare one documented option of a stage configuration dataclass.

    Args:
        default: Default value; omit for a required option. Lists need a tuple here.
        help: One sentence shown in ``--help`` (units in brackets, e.g. ``[s]``).
        choices: Allowed values of a string option.
        positional: Make it a command-line argument instead of an option.
        short: Single-letter alias, e.g. ``"-o"``.
        metavar: Placeholder shown in ``--help``.
    """
    meta = {"help": help, "choices": choices, "positional": positional, "short": short,
            "metavar": metavar}
    if isinstance(default, list):
        raise TypeError("use a tuple as default of a list setting")
    if default is _MISSING:
        return dataclasses.field(metadata=meta)
    if isinstance(default, tuple):
        return dataclasses.field(default_factory=lambda d=default: list(d), metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def is_required(fld: dataclasses.Field) -> bool:
    """True for an option declared without a default (``setting()`` without one)."""
    return fld.default is _MISSING and fld.default_factory is _MISSING


def load_yaml(path: Path | str) -> dict[str, Any]:
    """Read a YAML mapping strictly (:func:`~hzd_cli.io.strict_yaml.parse_yaml`); errors name the file."""
    p = Path(path)
    data = parse_yaml(read_text(p, "YAML file"), p)
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError("the top level must be a mapping of keys to values", file=p)
    return data


def section_of(data: dict[str, Any], section: str, file: Path | str | None) -> tuple[dict[str, Any], str]:
    """Pick one stage's section of a configuration mapping.

    A mapping whose keys include a stage name is sectioned (unknown top-level keys
    are then errors); otherwise it is taken as flat options of that one stage.

    Returns:
        The section's mapping and the key prefix used in error messages.
    """
    if any(k in STAGE_SECTIONS for k in data):
        unknown = [k for k in data if k not in STAGE_SECTIONS]
        if unknown:
            raise ConfigError(f"unknown section; known sections: {', '.join(STAGE_SECTIONS)}",
                              file=file, key=str(unknown[0]))
        sub = data.get(section) or {}
        if not isinstance(sub, dict):
            raise ConfigError("a section must be a mapping of option names to values",
                              file=file, key=section)
        return sub, f"{section}."
    return data, ""


def resolve(cls: type[T], *, file_values: dict[str, Any] | None = None, file: Path | str | None = None,
            prefix: str = "", flags: dict[str, Any] | None = None) -> T:
    """Build a config instance: defaults, then YAML values, then explicit flags.

    Args:
        cls: The stage's configuration dataclass.
        file_values: Options read from YAML (keys with dashes or underscores).
        file: The YAML file, for error messages.
        prefix: Key prefix for error messages (``"fit-human."``).
        flags: Options given explicitly on the command line (already typed by click).
    """
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    values: dict[str, Any] = {}
    for raw_key, raw in (file_values or {}).items():
        name = str(raw_key).replace("-", "_")
        if name not in fields:
            known = ", ".join(sorted(n.replace("_", "-") for n in fields))
            raise ConfigError(f"unknown option; known options: {known}", file=file,
                              key=f"{prefix}{raw_key}")
        values[name] = coerce(raw, hints[name], fields[name], file=file, key=f"{prefix}{raw_key}")
    for name, raw in (flags or {}).items():
        values[name] = coerce(raw, hints[name], fields[name], file=None,
                              key="--" + name.replace("_", "-"))
    missing = [n for n, f in fields.items() if n not in values and is_required(f)]
    if missing:
        name = missing[0]
        raise ConfigError("required option not given (as a flag or in the YAML file)",
                          file=file, key=f"{prefix}{name.replace('_', '-')}")
    return cls(**values)


def coerce(value: Any, hint: Any, fld: dataclasses.Field, *, file: Path | str | None, key: str) -> Any:
    """Check and convert one value to the field's declared type."""
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        inner = [a for a in args if a is not type(None)]
        if value is None and type(None) in args:
            return None
        hint, origin, args = inner[0], typing.get_origin(inner[0]), typing.get_args(inner[0])
    if origin is list:
        if isinstance(value, (str, int, float)) and not isinstance(value, bool):
            value = [value]
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"expected a list, got {type(value).__name__}", file=file, key=key)
        return [coerce(v, args[0], fld, file=file, key=key) for v in value]
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"expected true or false, got {value!r}", file=file, key=key)
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"expected an integer, got {shown(value)}", file=file, key=key)
        return _in_range(value, fld, file=file, key=key)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"expected a number, got {shown(value)}", file=file, key=key)
        return _in_range(float(value), fld, file=file, key=key)
    if hint is Path:
        if not isinstance(value, (str, Path)):
            raise ConfigError(f"expected a file path, got {shown(value)}", file=file, key=key)
        return Path(value)
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"expected a string, got {shown(value)}", file=file, key=key)
        choices = fld.metadata.get("choices")
        if choices and value not in choices:
            raise ConfigError(f"{shown(value)} is not one of: {', '.join(choices)}", file=file, key=key)
        if fld.name in ASSIGNMENT_RANGES:
            parsed = assigned_number(value, ASSIGNMENT_RANGES[fld.name])
            if isinstance(parsed, str):
                raise ConfigError(f"{shown(value)} {parsed}", file=file, key=key)
        return value
    raise TypeError(f"unsupported setting type {hint!r}")


def _in_range(value: float, fld: dataclasses.Field, *, file: Path | str | None, key: str) -> Any:
    """``value`` if it lies in the option's declared range, else a ConfigError naming the range."""
    allowed = RANGES[fld.name]
    if not allowed.contains(value):
        raise ConfigError(f"{shown(value)} is out of range for '{fld.name.replace('_', '-')}': must be {allowed}",
                          file=file, key=key)
    return value


def as_dict(config: Any) -> dict[str, Any]:
    """A config instance as a plain mapping with dashed keys (for YAML and artifacts)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(config):
        value = getattr(config, f.name)
        if isinstance(value, Path):
            value = str(value)
        out[f.name.replace("_", "-")] = value
    return out
