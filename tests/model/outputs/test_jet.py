"""Jets: value, Jacobian, rate and drift against finite differences along a motion."""

import numpy as np

from hzd_cli.model.outputs.jet import Jet, cos, sin


def f(x):
    """A nonlinear function written once for numbers and jets."""
    return sin(x[0]) * x[1] / (x[2] + 3.0) - cos(x[0] - x[2]) * 2.0 + x[1] * x[1]


def coordinate_jets(q, v):
    n = len(q)
    return [Jet(q[i], np.eye(n)[i], v[i], 0.0) for i in range(n)]


def test_jet_derivatives_match_finite_differences():
    rng = np.random.default_rng(3)
    q0, v0, a0 = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    jet = f(coordinate_jets(q0, v0))
    assert jet.value == np.float64(f(q0))
    h = 1e-6
    grad = [(f(q0 + h * e) - f(q0 - h * e)) / (2 * h) for e in np.eye(3)]
    np.testing.assert_allclose(jet.J, grad, atol=1e-8)
    hh = 1e-4
    rate = (f(path(hh)) - f(path(-hh))) / (2 * hh)
    accel = (f(path(hh)) - 2 * f(path(0.0)) + f(path(-hh))) / hh**2
    assert abs(jet.rate - rate) < 1e-7
    assert abs(jet.J @ a0 + jet.drift - accel) < 1e-5


def test_jet_arithmetic_with_constants():
    x = Jet(2.0, np.array([1.0, 0.0]), 0.5, 0.1)
    y = 3.0 - x * 2.0 + 1.0 / x
    assert y.value == 3.0 - 4.0 + 0.5
    np.testing.assert_allclose(y.J, [-2.0 - 0.25, 0.0])


def test_atan2_jet_matches_finite_differences():
    rng = np.random.default_rng(4)
    q0, v0, a0 = rng.normal(size=2) + 1.0, rng.normal(size=2), rng.normal(size=2)
    from hzd_cli.model.outputs.jet import atan2
    g = lambda x: atan2(x[0] - 0.3 * x[1], 2.0 * x[1] + x[0] * x[0])  # noqa: E731
    jet = g(coordinate_jets(q0, v0))
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    h = 1e-4
    assert abs(jet.value - g(q0)) < 1e-15
    assert abs(jet.rate - (g(path(h)) - g(path(-h))) / (2 * h)) < 1e-7
    assert abs(jet.J @ a0 + jet.drift - (g(path(h)) - 2 * g(path(0)) + g(path(-h))) / h**2) < 1e-5
