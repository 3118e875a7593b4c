"""YAML read strictly: UTF-8 text only, no key twice in a mapping, no alias bombs, no NaN or infinity.

:func:`parse_yaml` is ``yaml.safe_load`` with four more refusals, each a
:class:`~hzd_cli.errors.ConfigError` that names the file (and the line or key):

* a key given twice in one mapping (``yaml.safe_load`` silently keeps the last);
* aliases that expand to more than :data:`MAX_NODES` values (a few hundred bytes of
  nested aliases can stand for gigabytes, and printing them takes as long);
* a non-finite number (``.nan``, ``.inf``) anywhere in the document;
* text that is not UTF-8 (:func:`read_text`), e.g. a binary file given as YAML.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import yaml

from hzd_cli.errors import ConfigError

#: Most values (scalars, lists, mappings) a YAML document may expand to, aliases counted each time used.
MAX_NODES = 100_000

#: Longest text of a value shown in an error message [characters].
MAX_SHOWN = 80


def shown(value: Any) -> str:
    """``repr(value)`` cut to :data:`MAX_SHOWN` characters (an error never prints megabytes)."""
    text = repr(value)
    return text if len(text) <= MAX_SHOWN else f"{text[:MAX_SHOWN]}... ({len(text)} characters)"


def read_text(path: Path, what: str = "file") -> str:
    """The UTF-8 text of a file; a folder, a binary or a non-UTF-8 file is a ConfigError naming it."""
    if path.is_dir():
        raise ConfigError(f"is a folder, expected a {what}", file=path)
    if not path.is_file():
        raise ConfigError("no such file", file=path)
    data = path.read_bytes()
    nul = data.find(b"\0")
    if nul >= 0:
        raise ConfigError(f"is a binary file (NUL byte at offset {nul}), expected a text {what}", file=path)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ConfigError(f"is not UTF-8 text (byte 0x{data[error.start]:02x} at offset {error.start}), "
                          f"expected a text {what}", file=path) from None


class _DuplicateKey(Exception):
    """A key given twice in one mapping (carried to :func:`parse_yaml`, which names the file)."""

    def __init__(self, key: Any, first: int, again: int) -> None:
        super().__init__(key)
        self.key, self.first, self.again = key, first, again


class StrictLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a key given twice in one mapping (merge keys ``<<`` excepted)."""

    def construct_mapping(self, node: yaml.Node, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                line = key_node.start_mark.line + 1
                try:
                    if key in seen:
                        raise _DuplicateKey(key, seen[key], line)
                    seen[key] = line
                except TypeError:
                    continue  # an unhashable key: SafeLoader reports it itself
        return super().construct_mapping(node, deep=deep)


def _expanded_size(node: yaml.Node, memo: dict[int, int], limit: int) -> int:
    """Values ``node`` stands for, aliases expanded (counted once per use); stops past ``limit``."""
    if id(node) in memo:
        if memo[id(node)] < 0:
            return limit + 1  # an alias inside its own anchor: infinite
        return memo[id(node)]
    memo[id(node)] = -1
    total = 1
    if isinstance(node, yaml.SequenceNode):
        children = node.value
    elif isinstance(node, yaml.MappingNode):
        children = [n for pair in node.value for n in pair]
    else:
        children = []
    for child in children:
        total += _expanded_size(child, memo, limit)
        if total > limit:
            break
    memo[id(node)] = total
    return total


def _non_finite(data: Any, where: str = "") -> str | None:
    """Dotted key of the first NaN or infinite number in ``data`` (None when all are finite)."""
    if isinstance(data, float) and not math.isfinite(data):
        return where or "(the document)"
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for key, value in items:
        found = _non_finite(value, f"{where}.{key}" if where else str(key))
        if found is not None:
            return found
    return None


def parse_yaml(text: str, file: Path | str | None = None) -> Any:
    """Parse one YAML document strictly (see the module docstring); errors name ``file``."""
    loader = StrictLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node, {}, MAX_NODES) > MAX_NODES:
            raise ConfigError(f"its aliases expand to more than {MAX_NODES} values; write the values out",
                              file=file)
        data = loader.construct_document(node)
    except _DuplicateKey as dup:
        raise ConfigError(f"given twice in one mapping (line {dup.first} and line {dup.again})",
                          file=file, key=str(dup.key)[:MAX_SHOWN]) from None
    except yaml.YAMLError as error:
        raise ConfigError(f"not valid YAML ({str(error)[:400]})", file=file) from None
    finally:
        loader.dispose()
    bad = _non_finite(data)
    if bad is not None:
        raise ConfigError("not a finite number (NaN and infinity are not allowed)", file=file, key=bad[:MAX_SHOWN])
    return data
