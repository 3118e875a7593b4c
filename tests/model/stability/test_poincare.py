"""The Poincare machinery on a linear hybrid system whose return map is known exactly."""

import numpy as np
from scipy.integrate import solve_ivp

from hzd_cli.model.stability.poincare import (
    central_difference_jacobian,
    newton_fixed_point,
)

A = np.array([[-0.4, 1.0], [-2.0, -0.3]])
RESET = np.array([[0.5, 0.1], [0.0, 0.7]])
OFFSET = np.array([0.2, 0.05])
T = 0.8


def return_map(x):
    """Flow xdot = A x for the fixed time T (a guard t = T), then the affine reset."""
    sol = solve_ivp(lambda t, y: A @ y, (0.0, T), x, method="DOP853", rtol=1e-12, atol=1e-13)
    return RESET @ sol.y[:, -1] + OFFSET


def exact():
    w, V = np.linalg.eig(A)
    flow = np.real(V @ np.diag(np.exp(w * T)) @ np.linalg.inv(V))
    return RESET @ flow


def test_jacobian_of_a_linear_hybrid_system_is_exact():
    jac = central_difference_jacobian(return_map, np.array([0.3, -0.2]), 1e-3)
    np.testing.assert_allclose(jac, exact(), atol=1e-10)


def test_newton_finds_the_fixed_point_in_one_step():
    DP = exact()
    x_star = np.linalg.solve(np.eye(2) - DP, OFFSET)
    x, iterations, residual = newton_fixed_point(return_map, np.zeros(2), DP, tol=1e-11)
    np.testing.assert_allclose(x, x_star, atol=1e-11)
    assert iterations <= 2 and residual < 1e-11


def test_event_guard_return_map_matches_its_saltation_derivative():
    """A 1-D system xdot = -x + 2 from x+ = x/2 until x = 1.5: P(x) = 2 - (2 - x/2) e^{-T(x)} = 1.5,
    so P is constant on the guard and its derivative is zero."""
    def p(x):
        def guard(t, y):
            return y[0] - 1.5
        guard.terminal, guard.direction = True, 1
        sol = solve_ivp(lambda t, y: -y + 2.0, (0, 10), [x[0] / 2], events=guard, rtol=1e-12, atol=1e-12)
        return sol.y_events[0][0]
    jac = central_difference_jacobian(p, np.array([1.5]), 1e-4)
    assert abs(jac[0, 0]) < 1e-8
