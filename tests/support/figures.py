"""``hzd plot`` as a user calls it, the files each artifact kind gives, and PNG headers."""

from __future__ import annotations

import struct
from pathlib import Path

from click.testing import CliRunner

from hzd_cli.cli.main import hzd

#: The xdist group of the test modules that use the session fixture ``artifacts`` (tests/conftest.py),
#: so that one worker builds it (`make test` runs `--dist loadgroup`).
ARTIFACTS_GROUP = "session-artifacts"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
EXPECTED = {
    "fit": {"fit_outputs.png"},
    "optimize": {"optimize_outputs.png"},
    "simulate": {"simulate_outputs.png", "simulate_phase.png", "simulate_tiles.png", "simulate_torques.png"},
    "stability": {"stability_eigenvalues.png"},
}


def plot(*args: str):
    return CliRunner().invoke(hzd, ["plot", *map(str, args)])


def png_size(path: Path) -> tuple[int, int]:
    """Width and height from a PNG's IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])
