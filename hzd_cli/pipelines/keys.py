"""Keys of pipeline work: what decides that ``hzd run`` skips a stage and ``hzd sweep`` an item.

A key is the sha256 of a JSON payload (sorted keys) that holds everything the work's result
depends on (its resolved options and the sha256 of its input files) and the package
version: equal keys, equal results, so the work is not done again. ``hzd run`` adds the
sources of hzd (:func:`code_version`), since a run is re-made after a code change; a
sweep's library outlives code changes, so its items' keys leave them out.
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path
from typing import Any

import hzd_cli
from hzd_cli import __version__


def work_key(payload: dict[str, Any]) -> str:
    """sha256 of ``payload`` with the package version, as sorted JSON."""
    return hashlib.sha256(json.dumps(payload | {"version": __version__}, sort_keys=True).encode()).hexdigest()


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    """sha256 of the hzd_cli package's .py sources (read once per process: the code that runs)."""
    root = Path(hzd_cli.__file__).parent
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()
