"""Finite-difference Jacobians of the simulation-based problems on worker processes
(:class:`~hzd_cli.model.optimization.multi_domain.DifferenceJacobians`), on a problem whose rows
solve an inner equation by Newton from the last solution, as the gait constructions do."""

import numpy as np
import pytest

from hzd_cli.model.optimization.multi_domain import DifferenceJacobians, _perturbed_constraints

STEP = 1e-7


class InnerNewton:
    """Rows of s(x), the root of s^3 + s = sum(x), by ``iterations`` Newton steps from the last root:
    with few steps the rows depend on where the solve starts, as a warm-started construction's do."""

    def __init__(self, iterations: int) -> None:
        self.iterations, self.s = iterations, 0.0

    def _root(self, x: np.ndarray) -> float:
        s, target = self.s, float(np.sum(x))
        for _ in range(self.iterations):
            s -= (s**3 + s - target) / (3.0 * s**2 + 1.0)
        self.s = s
        return s

    def equalities(self, x: np.ndarray) -> np.ndarray:
        s = self._root(x)
        return np.array([s, s * x[0]])

    def inequalities(self, x: np.ndarray) -> np.ndarray:
        return np.array([x[1] - self.s**2])

    def warm_starts(self) -> float:
        return self.s

    def set_warm_starts(self, state: float) -> None:
        self.s = state


X = np.array([0.3, -1.2, 2.0, 0.7, 1.1, -0.4])


@pytest.mark.parametrize("workers", [1, 2])
def test_each_column_starts_from_the_base_points_warm_start_whatever_the_worker(workers):
    """Recomputed here in reverse order, column by column from the base point's warm start, the
    Jacobian is the one taken on ``workers`` processes, to rounding: no column inherits the inner
    solve of the column its process evaluated before (with 2 Newton steps that would move it by
    far more than 1e-9)."""
    problem = InnerNewton(iterations=2)
    problem.s = 0.5
    with DifferenceJacobians(problem, STEP, workers) as jacobians:
        Je, Ji = jacobians.both(X)
    J = np.vstack([Je, Ji])
    problem.s = 0.5
    f0 = np.concatenate([problem.equalities(X), problem.inequalities(X)])
    warm = problem.warm_starts()
    for k in reversed(range(X.size)):
        h = STEP * max(1.0, abs(X[k]))
        column = (_perturbed_constraints(problem, (X, k, h, warm)) - f0) / h
        assert np.max(np.abs(J[:, k] - column)) < 1e-9 * max(1.0, np.max(np.abs(column))), k
    assert problem.warm_starts() != warm                 # the recomputation moved it: the test can fail


def test_converged_rows_give_the_analytic_jacobian():
    """With the inner root converged, the forward differences are ds/dx = 1 / (3 s^2 + 1) per
    column (and the rows built on it) to the forward difference's O(h)."""
    problem = InnerNewton(iterations=60)
    with DifferenceJacobians(problem, STEP, 2) as jacobians:
        Je, Ji = jacobians.both(X)
    s = problem._root(X)
    ds = np.full(X.size, 1.0 / (3.0 * s**2 + 1.0))
    expected_e = np.vstack([ds, s * np.eye(1, X.size, 0)[0] + X[0] * ds])
    expected_i = np.eye(1, X.size, 1) - 2.0 * s * ds
    assert np.allclose(Je, expected_e, atol=1e-6) and np.allclose(Ji, expected_i, atol=1e-6)
