"""Sweep YAML files with absolute subject paths."""

from __future__ import annotations

from pathlib import Path

import yaml

from tests.support.paths import REPO


def sweep_yaml(path: Path, **section) -> Path:
    """A sweep YAML with absolute subject paths (so that it runs from any folder)."""
    path.write_text(yaml.safe_dump({"sweep": {"base": {"starts": 1}, **section}}))
    return path


def subject(n: int) -> str:
    return str(REPO / "data" / f"subject{n}.csv")
