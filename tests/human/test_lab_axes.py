"""The vertical axis of a lab frame and the rotation that makes it Y."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hzd_cli.human.lab_axes import parse_axis, to_y_up


@pytest.mark.parametrize("axis", ["X", "Y", "Z", "-X", "-Y", "-Z"])
def test_vertical_axis_rotation_is_proper(axis: str) -> None:
    up = parse_axis(axis, Path("x"))
    basis = to_y_up(np.eye(3), up)
    assert np.linalg.det(basis) == pytest.approx(1.0)
    vertical = np.zeros((1, 3))
    vertical[0, up[0]] = up[1]
    np.testing.assert_allclose(to_y_up(vertical, up), [[0, 1, 0]])
