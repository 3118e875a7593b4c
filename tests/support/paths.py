"""Where the tests find the repository's files."""

from __future__ import annotations

from pathlib import Path

#: The repository root (configs/, data/, robots/ are below it).
REPO = Path(__file__).resolve().parents[2]
