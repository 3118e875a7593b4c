"""The composite-step SQP of :mod:`hzd_cli.model.optimization.constrained_least_squares` on problems with known
solutions, and its QP (2) against scipy's SLSQP."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from hzd_cli.model.optimization.constrained_least_squares import (
    solve_constrained_least_squares,
    tangential_step,
)
from tests.support.call_log import logged


def test_tangential_step_is_the_qp_minimizer():
    """(2) with random data: the active-set solution meets the constraints and its value equals
    SLSQP's on the same QP to 1e-8."""
    rng = np.random.default_rng(7)
    n = 8
    M = rng.normal(size=(n, n))
    H, f = M @ M.T + 0.1 * np.eye(n), rng.normal(size=n) * 3.0
    Je, Jg = rng.normal(size=(2, n)), rng.normal(size=(12, n))
    b = -np.abs(rng.normal(size=12)) * 0.3
    b[:3] = 0.0                                         # rows binding at t = 0
    t = tangential_step(H, f, Je, Jg, b)
    assert np.allclose(Je @ t, 0.0, atol=1e-10) and np.all(Jg @ t >= b - 1e-10)

    def q(z):
        return 0.5 * z @ H @ z + f @ z

    ref = minimize(q, np.zeros(n), jac=lambda z: H @ z + f, method="SLSQP",
                   constraints=[{"type": "eq", "fun": lambda z: Je @ z, "jac": lambda z: Je},
                                {"type": "ineq", "fun": lambda z: Jg @ z - b, "jac": lambda z: Jg}],
                   options={"ftol": 1e-14, "maxiter": 500})
    assert ref.success
    assert q(t) == pytest.approx(q(ref.x), abs=1e-8)


def circle(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x^2 + y^2 = 1 with y >= 0.6 and x >= 0.7: feasible only on the arc between (0.8, 0.6) and (0.7, 0.714)."""
    return np.array([x @ x - 1.0]), np.array([x[1] - 0.6, x[0] - 0.7])


def circle_jacobians(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return 2.0 * x[None, :], np.array([[0.0, 1.0], [1.0, 0.0]])


@pytest.mark.parametrize("target, expected", [((2.0, 2.0), (np.sqrt(0.5), np.sqrt(0.5))),   # interior of the arc
                                              ((3.0, 0.0), (0.8, 0.6)),                        # y >= 0.6 binds
                                              ((0.0, 3.0), (0.7, np.sqrt(1 - 0.49)))])         # x >= 0.7 binds
def test_finds_the_constrained_minimum_on_the_arc(target, expected):
    """min |x - target|^2 on the arc: the nearest point of the arc, where one inequality may bind,
    from a feasible and from an infeasible start."""
    objective = (lambda x: x - np.asarray(target), lambda x: np.eye(2))
    for start in ((0.75, np.sqrt(1 - 0.75 ** 2)), (2.0, -1.0)):
        sol = solve_constrained_least_squares(circle, circle_jacobians, objective, np.array(start),
                                              tolerance=1e-10, max_evaluations=200)
        assert sol.success, sol.message
        assert np.allclose(sol.x, expected, atol=1e-6), (start, sol.x)


def test_the_box_and_broyden_updates():
    """The box joins the inequalities (x <= 0.75 binds instead of the nearest point 0.7071...
    being cut off: here the target pulls to x = 1), and with Jacobian reuse the answer is the same."""
    objective = (lambda x: x - np.array([3.0, 0.0]), lambda x: np.eye(2))
    for refresh in (1, 4):
        sol = solve_constrained_least_squares(circle, circle_jacobians, objective, np.array([0.72, 0.69]),
                                              lower=np.array([-5.0, -5.0]), upper=np.array([0.75, 5.0]),
                                              tolerance=1e-10, refresh=refresh)
        assert sol.success, sol.message
        assert np.allclose(sol.x, [0.75, np.sqrt(1 - 0.75 ** 2)], atol=1e-6)


def test_arc_converges_in_few_jacobians():
    """The curvature of the Lagrangian measured along the steps (B of :func:`curvature_update`):
    the interior point of the arc in at most 15 Jacobians from either start (7 and 12 measured;
    with B = 0, Gauss-Newton on the cost alone, 135 without converging and 41)."""
    objective = (lambda x: x - 2.0, lambda x: np.eye(2))
    for start in ((0.75, np.sqrt(1 - 0.75 ** 2)), (2.0, -1.0)):
        sol = solve_constrained_least_squares(circle, circle_jacobians, objective, np.array(start), tolerance=1e-10,
                                              ftol=1e-14)
        assert np.allclose(sol.x, [np.sqrt(0.5), np.sqrt(0.5)], atol=1e-7) and sol.njev <= 15, (start, sol.njev)


@pytest.mark.parametrize("limit", range(3, 12))
def test_no_jacobian_is_taken_that_no_step_could_use(limit):
    """At the evaluation limit the last call is a constraint evaluation, never a Jacobian (one costs
    n + 1 simulations in the multi-domain problems), from the near start of the arc above, where
    every step is accepted. A trial step with its second-order correction counts two, so the limit
    may be passed by one."""
    calls, constraints, jacobians = logged(circle, circle_jacobians)
    objective = (lambda x: x - 2.0, lambda x: np.eye(2))
    sol = solve_constrained_least_squares(constraints, jacobians, objective, np.array([0.75, np.sqrt(1 - 0.75 ** 2)]),
                                          tolerance=1e-10, ftol=1e-14, max_evaluations=limit, refresh=1)
    assert sol.nfev <= limit + 1 and calls[-1] == "evaluation", calls
    assert sol.njev == calls.count("jacobian") >= 1


def test_curvature_update_meets_the_measured_curvature():
    """s^T B+ s equals the measured curvature (from B = 0 and from a positive definite B), and with
    a negative one it is zero and B+ stays positive semidefinite."""
    from hzd_cli.model.optimization.constrained_least_squares import curvature_update
    rng = np.random.default_rng(5)
    M = rng.normal(size=(4, 4))
    B, s = M @ M.T, rng.normal(size=4)
    for start in (np.zeros((4, 4)), B):
        for target in (2.5, 40.0):
            assert s @ curvature_update(start, s, target) @ s == pytest.approx(target)
            assert np.linalg.eigvalsh(curvature_update(start, s, target)).min() >= -1e-10
    negative = curvature_update(B, s, -3.0)
    assert s @ negative @ s == pytest.approx(0.0, abs=1e-9) and np.linalg.eigvalsh(negative).min() >= -1e-10


def rosenbrock(x: np.ndarray) -> np.ndarray:
    return np.array([1.0 - x[0], 10.0 * (x[1] - x[0] ** 2)])


def rosenbrock_jacobian(x: np.ndarray) -> np.ndarray:
    return np.array([[-1.0, 0.0], [-20.0 * x[0], 10.0]])


def test_nonlinear_residuals_under_an_inequality_match_slsqp():
    """Rosenbrock's residuals (a curved cost) inside the disc x^2 + y^2 <= 0.5, which binds (the
    unconstrained minimum (1, 1) is outside): the minimizer equals SLSQP's to 1e-6."""
    def constraints(x):
        return np.zeros(0), np.array([0.5 - x @ x])

    def jacobians(x):
        return np.zeros((0, 2)), -2.0 * x[None, :]

    sol = solve_constrained_least_squares(constraints, jacobians, (rosenbrock, rosenbrock_jacobian),
                                          np.array([-0.5, 0.3]), tolerance=1e-12, ftol=1e-15, max_evaluations=400)
    ref = minimize(lambda x: rosenbrock(x) @ rosenbrock(x), np.array([-0.5, 0.3]), method="SLSQP",
                   jac=lambda x: 2.0 * rosenbrock_jacobian(x).T @ rosenbrock(x),
                   constraints=[{"type": "ineq", "fun": lambda x: 0.5 - x @ x, "jac": lambda x: -2.0 * x}],
                   options={"ftol": 1e-15, "maxiter": 500})
    assert sol.success and ref.success
    assert np.allclose(sol.x, ref.x, atol=1e-6), (sol.x, ref.x)
    assert 0.5 - sol.x @ sol.x == pytest.approx(0.0, abs=1e-10)
