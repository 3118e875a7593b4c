"""The exact derivatives of the restricted Poincare map (delta, W, zeta-, zeta_min, duration) in the gait
parameters agree with central differences of HybridZeroDynamics.restricted_map, on subject 1's
under-actuated kneed biped at the fit and near it."""

import numpy as np
import pytest

from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import momentum_terms
from hzd_cli.model.zero_dynamics.phzd_sensitivity import point_sensitivity
from hzd_cli.model.zero_dynamics.restricted_map_sensitivity import grid_weights, restricted_map_sensitivity
from tests.support.under_actuated import subject1_under_actuated
#: Largest accepted error relative to the largest entry of each derivative (measured: below 1e-8).
TOLERANCE = 1e-6
#: Relative difference step (the map's Newton solutions are accurate to ~1e-11).
STEP = 1e-5
QUANTITIES = ("delta", "work", "zeta_minus", "zeta_min")


@pytest.fixture(scope="module")
def pieces():
    p = subject1_under_actuated()
    return p.constraints, p.zero_dynamics, p.template


def integrand(zero_dynamics, q: np.ndarray, w: np.ndarray) -> float:
    """m g (x_com - x_c) a at a node, as the map integrates it."""
    a, torque = momentum_terms(zero_dynamics.robot, zero_dynamics.contact_point, q, w)
    return a * torque


def values(pieces, x: np.ndarray, quantities: tuple[str, ...] = QUANTITIES) -> np.ndarray:
    constraints, zero_dynamics, template = pieces
    gait = template.with_vector(x)
    r = zero_dynamics.restricted_map(gait, constraints.point(gait))
    return np.array([getattr(r, name) for name in quantities])


@pytest.mark.parametrize("perturbation", [0.0, 0.02])
def test_every_derivative_of_the_restricted_map_agrees_with_central_differences(pieces, perturbation):
    constraints, zero_dynamics, template = pieces
    x = template.vector() * (1.0 + perturbation * np.random.default_rng(1).standard_normal(template.vector().size))
    gait = template.with_vector(x)
    point = constraints.point(gait)
    r = zero_dynamics.restricted_map(gait, point)
    # a well-conditioned point: the dense grid's smallest W is apart from the next smallest by far more than a
    # difference step moves them (so both differences see the same argmin)
    grid = np.sort(grid_weights(len(r.configurations)) @ np.array(
        [integrand(zero_dynamics, q, w) for q, w in zip(r.configurations, r.velocities)]))
    assert grid[1] - grid[0] > 1e-4 * abs(grid[0])
    exact = restricted_map_sensitivity(zero_dynamics, gait, point, r, point_sensitivity(constraints, gait, point))
    steps = STEP * np.maximum(1.0, np.abs(x))
    columns = [(values(pieces, x + h * e) - values(pieces, x - h * e)) / (2 * h) for h, e in zip(steps, np.eye(x.size))]
    differences = np.stack(columns, axis=1)
    for name, row in zip(QUANTITIES, differences):
        derivative = getattr(exact, name)
        assert derivative.shape == x.shape
        error = np.max(np.abs(derivative - row)) / np.max(np.abs(row))
        assert error < TOLERANCE, (name, error)


@pytest.mark.parametrize("perturbation", [0.0, 0.02])
def test_the_duration_s_derivative_agrees_with_central_differences(pieces, perturbation):
    """At the fit the hip stops (zeta reaches 0, the duration is infinite); at twice its v_hip the step lasts
    0.566 s with zeta_min / zeta- = 0.18."""
    constraints, zero_dynamics, template = pieces
    x = template.vector() * (1.0 + perturbation * np.random.default_rng(2).standard_normal(template.vector().size))
    x[0] = 2.0 * template.vector()[0]
    gait = template.with_vector(x)
    point = constraints.point(gait)
    r = zero_dynamics.restricted_map(gait, point)
    assert 0.3 < r.duration < 1.0
    exact = restricted_map_sensitivity(zero_dynamics, gait, point, r, point_sensitivity(constraints, gait, point))
    steps = STEP * np.maximum(1.0, np.abs(x))
    row = np.array([(values(pieces, x + h * e, ("duration",)) - values(pieces, x - h * e, ("duration",)))[0] / (2 * h)
                    for h, e in zip(steps, np.eye(x.size))])
    assert np.max(np.abs(exact.duration - row)) / np.max(np.abs(row)) < TOLERANCE
