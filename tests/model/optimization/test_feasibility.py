"""The Levenberg-Marquardt solver of equality and inequality constraints
(:mod:`hzd_cli.model.optimization.feasibility`) on problems with known solutions."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.model.optimization.feasibility import linearized_step, solve_feasibility
from tests.support.call_log import logged


def circle(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x^2 + y^2 = 1 with y >= 0.6 and x >= 0.7: feasible only on the arc between (0.8, 0.6) and (0.7, 0.714)."""
    return np.array([x @ x - 1.0]), np.array([x[1] - 0.6, x[0] - 0.7])


def circle_jacobians(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return 2.0 * x[None, :], np.array([[0.0, 1.0], [1.0, 0.0]])


def test_linearized_step_solves_the_piecewise_quadratic():
    """(1) for one equality and one inequality: the step minimizes |e + J d|^2 + |min(0, g + G d)|^2
    (checked against a dense grid), whatever the active set at d = 0."""
    e, Je = np.array([0.3]), np.array([[1.0, 2.0]])
    g, Jg = np.array([0.2]), np.array([[1.0, -1.0]])          # satisfied at d = 0, violated along -Je
    damping = np.full(2, 1e-3)
    d = linearized_step(e, Je, g, Jg, damping)

    def model(z: np.ndarray) -> np.ndarray:
        return (e[0] + z @ Je[0]) ** 2 + np.minimum(0.0, g[0] + z @ Jg[0]) ** 2 + z ** 2 @ damping

    axis = np.linspace(-1.0, 1.0, 801)
    grid = np.stack(np.meshgrid(axis, axis), axis=-1).reshape(-1, 2)
    assert model(d[None, :])[0] <= model(grid).min() + 1e-6
    assert g[0] + Jg[0] @ d >= -1e-3          # the step does not cross the satisfied inequality


@pytest.mark.parametrize("start", [(2.0, 2.0), (0.1, 1.5), (1.5, -0.5)])
def test_reaches_the_feasible_arc_from_afar(start):
    sol = solve_feasibility(circle, circle_jacobians, np.array(start), tolerance=1e-12, max_evaluations=100)
    assert sol.success, sol.message
    e, g = circle(sol.x)
    assert abs(e[0]) <= 1e-12 and np.all(g >= -1e-12)


def test_box_bounds_are_respected():
    """The box joins the inequalities: with x <= 0.75 the solution is on the arc left of it."""
    sol = solve_feasibility(circle, circle_jacobians, np.array([2.0, 2.0]), lower=np.array([-5.0, -5.0]),
                            upper=np.array([0.75, 5.0]), tolerance=1e-12)
    assert sol.success and sol.x[0] <= 0.75 + 1e-12 and sol.x[0] >= 0.7 - 1e-12


def test_a_locally_infeasible_system_says_so():
    """x^2 + 1 = 0 has no real root: the violation's minimum is at x = 0, and the solver stops there."""
    sol = solve_feasibility(lambda x: (np.array([x[0] ** 2 + 1.0]), np.zeros(0)),
                            lambda x: (np.array([[2.0 * x[0]]]), np.zeros((0, 1))), np.array([1.3]))
    assert not sol.success
    assert "locally infeasible" in sol.message or "limit" in sol.message
    assert abs(sol.x[0]) < 1e-2 and sol.violation == pytest.approx(1.0, abs=1e-3)


def banana(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A curved system: 10 (y - x^2) = 0, 1 - x = 0 (Rosenbrock's residuals), root (1, 1), and z^3 + z = 2 (root 1)."""
    return np.array([10.0 * (x[1] - x[0] ** 2), 1.0 - x[0], x[2] ** 3 + x[2] - 2.0]), np.array([x[1] + 5.0])


def banana_jacobians(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return (np.array([[-20.0 * x[0], 10.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 3.0 * x[2] ** 2 + 1.0]]),
            np.array([[0.0, 1.0, 0.0]]))


@pytest.mark.parametrize("refresh", [1, 3, 10])
def test_broyden_updates_between_jacobians_reach_the_same_root(refresh):
    """With ``refresh`` > 1 the Jacobian is reused with rank-one updates: the root is the same and
    fewer Jacobians are taken than by plain Levenberg-Marquardt."""
    count = [0]

    def jacobians(x):
        count[0] += 1
        return banana_jacobians(x)

    sol = solve_feasibility(banana, jacobians, np.array([-1.2, 1.0, 3.0]), tolerance=1e-12, max_evaluations=400,
                            refresh=refresh)
    assert sol.success, sol.message
    assert np.allclose(sol.x, [1.0, 1.0, 1.0], atol=1e-10)
    assert sol.njev == count[0]
    if refresh > 1:
        plain = solve_feasibility(banana, banana_jacobians, np.array([-1.2, 1.0, 3.0]), tolerance=1e-12,
                                  max_evaluations=400)
        assert sol.njev < plain.njev


@pytest.mark.parametrize("limit", range(3, 12))
def test_no_jacobian_is_taken_that_no_step_could_use(limit):
    """At the evaluation limit the last call is a constraint evaluation, never a Jacobian (a Jacobian
    costs n + 1 simulations in the multi-domain problems): each Jacobian is followed by a trial step."""
    calls, constraints, jacobians = logged(banana, banana_jacobians)
    sol = solve_feasibility(constraints, jacobians, np.array([-1.2, 1.0, 3.0]), tolerance=1e-12,
                            max_evaluations=limit)
    assert not sol.success and sol.nfev <= limit and calls[-1] == "evaluation", calls
    assert sol.njev == calls.count("jacobian") >= 1


def test_broyden_update_is_the_least_change_meeting_the_secant_condition():
    """J+ d = c, and J+ - J is rank one along d (Nocedal & Wright (11.27))."""
    from hzd_cli.model.optimization.feasibility import broyden_update
    rng = np.random.default_rng(3)
    J, d, c = rng.normal(size=(4, 3)), rng.normal(size=3), rng.normal(size=4)
    J1 = broyden_update(J, d, c)
    assert np.allclose(J1 @ d, c)
    assert np.linalg.matrix_rank(J1 - J) == 1
    w = rng.normal(size=3)
    w -= (w @ d) / (d @ d) * d
    assert np.allclose((J1 - J) @ w, 0.0)
