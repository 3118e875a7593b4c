"""Stability figures from plain arrays."""

import numpy as np

from hzd_cli.stages.figures.stability import plot_eigenvalues
from tests.support.figures import png_size


def test_figure_functions_take_plain_arrays(tmp_path):
    """An unstable spectrum on a linear axis, as a report generator would call it."""
    path = plot_eigenvalues(tmp_path / "eig.png", np.array([1.2, 0.5 + 0.3j, 0.5 - 0.3j]), title="test")
    assert png_size(path)[0] > 600
