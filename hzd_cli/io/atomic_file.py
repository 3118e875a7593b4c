"""A file that appears at its path complete or not at all (figures, animations).

For writers that take a path (matplotlib's ``savefig``, its animation writers): they write a
temporary file beside the target, with the target's suffix so that the format is recognised,
which is renamed over the target only when they finished without an exception (Ctrl-C too).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def atomic_path(path: Path | str) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` if the body succeeds, else remove it."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.stem}.{os.getpid()}.tmp{target.suffix}")
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()
