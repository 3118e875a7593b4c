"""Hermite-Simpson defects: exact on cubics, graded intervals, derivatives by differences."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.model.optimization.collocation import hermite_simpson as hs
from hzd_cli.model.optimization.collocation.rows import Assembly


def cubic(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, v, a of a cubic in two coordinates (P, 2): Hermite-Simpson integrates it exactly."""
    c = np.array([[0.3, -1.0], [1.2, 0.5], [-2.0, 0.7], [0.9, 1.5]])
    q = c[0] + c[1] * t[:, None] + c[2] * t[:, None] ** 2 + c[3] * t[:, None] ** 3
    v = c[1] + 2 * c[2] * t[:, None] + 3 * c[3] * t[:, None] ** 2
    a = 2 * c[2] + 6 * c[3] * t[:, None]
    return q, v, a


def layout(P: int, nv: int) -> dict[str, np.ndarray]:
    return {n: k * P * nv + np.arange(P * nv).reshape(P, nv) for k, n in enumerate(("q", "v", "a"))}


@pytest.mark.parametrize("first, last", [(1.0, 1.0), (0.25, 1.0), (0.25, 0.25)])
def test_defects_vanish_on_a_cubic_for_any_grading(first: float, last: float) -> None:
    T, f = 0.7, hs.interval_fractions(5, first, last)
    q, v, a = cubic(T * hs.point_fractions(f))
    group = hs.defects("d", {"q": q, "v": v, "a": a}, layout(q.shape[0], 2), T, 999, f)
    assert np.max(np.abs(group.values)) < 1e-12


def test_fractions_sum_to_one_and_the_first_interval_is_shorter() -> None:
    f = hs.interval_fractions(8, 0.25)
    assert f.sum() == pytest.approx(1.0)
    assert f[0] == pytest.approx(0.25 * f[-1], rel=0.05)
    assert np.all(np.diff(f) >= 0)
    p = hs.point_fractions(f)
    assert p.size == hs.points(8) and p[0] == 0.0 and p[-1] == 1.0
    assert np.allclose(p[1::2], 0.5 * (p[:-1:2] + p[2::2]))


def test_grading_at_both_ends_is_symmetric() -> None:
    """Graded towards the guard as well (``last``): the mesh mirrors the one graded at the impact."""
    f = hs.interval_fractions(12, 0.25, 0.25)
    assert f.sum() == pytest.approx(1.0) and np.allclose(f, f[::-1])
    assert f[0] == pytest.approx(0.25 * f[6], rel=0.05) and f[0] < f[1] < f[2]


def test_defect_derivatives_match_differences() -> None:
    rng = np.random.default_rng(3)
    P, nv, T, f = 7, 2, 0.5, hs.interval_fractions(3, 0.5)
    index = layout(P, nv)
    z = rng.normal(size=3 * P * nv + 1)

    def group(z: np.ndarray):
        values = {n: z[i] for n, i in index.items()}
        return hs.defects("d", values, index, float(z[-1]), z.size - 1, f)

    z[-1] = T
    g = group(z)
    assembly = Assembly([g])
    J = np.zeros((g.values.size, z.size))
    np.add.at(J, (assembly.rows, assembly.cols), assembly.jacobian([g]))
    numeric = np.empty_like(J)
    for j in range(z.size):
        step = np.zeros(z.size)
        step[j] = 1e-6
        numeric[:, j] = (group(z + step).values - group(z - step).values) / 2e-6
    assert np.max(np.abs(J - numeric)) < 1e-7
