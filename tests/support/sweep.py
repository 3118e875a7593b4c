"""Sweep YAML files with absolute subject paths."""

from __future__ import annotations

from pathlib import Path

import yaml

from tests.support.paths import REPO


#: The stability options of configs/sweep_fast.yaml (its fast Poincare map).
FAST_STABILITY = {"verify": False, "rtol": 1e-6, "atol": 1e-6}


def sweep_yaml(path: Path, **section) -> Path:
    """A sweep YAML with absolute subject paths (so that it runs from any folder), with the fast
    sweep's stability options unless ``section`` gives its own."""
    path.write_text(yaml.safe_dump({"sweep": {"base": {"starts": 1}, "stability": FAST_STABILITY, **section}}))
    return path


def subject(n: int) -> str:
    return str(REPO / "data" / f"subject{n}.csv")
