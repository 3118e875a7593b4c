"""The vertical axis of a lab frame, and the rotation that makes it Y.

Every reader returns positions with lab Y vertical (up positive), the convention of the
stage. Labs differ: most C3D files are Z up, OpenSim and the Fukuchi / BMClab files Y up.
A vertical axis is written ``X``, ``Y``, ``Z`` or with a sign (``+Z``, ``-Y``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError

_AXES = {"X": 0, "Y": 1, "Z": 2}


def parse_axis(text: str, path: Path, where: str = "--vertical-axis") -> tuple[int, float]:
    """``'+Z'`` -> (2, +1.0); an InputDataError naming ``where`` for anything else."""
    spec = str(text).strip().upper()
    sign = -1.0 if spec.startswith("-") else 1.0
    axis = spec.lstrip("+-")
    if axis not in _AXES:
        raise InputDataError(f"vertical axis {text!r} is not X, Y or Z", file=path, column=where,
                             hint="give the vertical axis with --vertical-axis (X, Y, Z, -X, -Y or -Z)")
    return _AXES[axis], sign


def to_y_up(xyz: np.ndarray, up: tuple[int, float]) -> np.ndarray:
    """Rotate positions so that the vertical axis ``up`` = (index, sign) becomes +Y.

    Args:
        xyz: Positions, shape (N, 3).
        up: From :func:`parse_axis`.

    Returns:
        Shape (N, 3). The rotation is proper (no mirror image): the cyclic permutation of
        the axes that brings the vertical to Y, then, for a downward axis, a half turn
        about the new X.
    """
    index, sign = up
    rolled = np.roll(xyz, 1 - index, axis=1)
    if sign < 0:
        rolled = rolled * np.array([1.0, -1.0, -1.0])
    return rolled


def rotate_trial_markers(markers: dict[str, np.ndarray], up: tuple[int, float]) -> dict[str, np.ndarray]:
    """:func:`to_y_up` for every marker of a trial."""
    return {name: to_y_up(xyz, up) for name, xyz in markers.items()}
