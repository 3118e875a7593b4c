"""The closed-form PHZD constraints of Ames 2011 Theorem 1 on the published Table 2 gait."""

import numpy as np

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from tests.support.paths import REPO


def table2_residuals(placement):
    spec = load_gait(REPO / "configs" / "ames2011_table2_s1_gait.yaml")
    system = HybridSystem(load_robot("kneed_biped", published_parameters("ames_s1", placement)), "full")
    p = PHZDConstraints(system).point(spec.gait)
    return p.c1, p.c2


def test_published_table2_satisfies_c1_c2_to_its_rounding_with_point_masses():
    """Bounds: first-order effect of rounding the printed parameters (half a unit of the last
    digit) and the printed masses and lengths (Fig. 2(b)), measured in bench/../ and here."""
    c1, c2 = table2_residuals("ames")
    assert np.max(np.abs(c1)) < 3e-3          # rad (or slope): bound from rounding ~2.5e-3
    assert np.max(np.abs(c2)) < 0.1           # rad/s: bound from rounding ~0.1
    _, c2_winter = table2_residuals("winter")
    assert np.max(np.abs(c2_winter)) > 1.0    # Winter's placement leaves (C2) off by order one


def test_a_sweep_along_tau_keeps_its_branch_when_a_guess_is_on_another(optimized):
    """A swing leg turned by pi solves (43) too (its slope output cannot tell), so a guess from another
    gait on that branch converges there; configuration_along must continue the sweep instead."""
    _, path = optimized
    spec = load_gait(path)
    system = HybridSystem(spec.robot.build(), "under")
    constraints = PHZDConstraints(system)
    point = constraints.point(spec.gait)
    tau = 0.8 * point.tau_end                  # where subject 4's under-actuated design met the other branch
    previous = constraints.configuration_at(spec.gait, tau - 0.01, point.tau_start, point.q_plus)
    continued = constraints.configuration_at(spec.gait, tau, point.tau_start, previous)
    turned = continued.copy()
    turned[system.robot.coordinate_index("right_thigh_pitch")] += np.pi
    on_other_branch = constraints.configuration_at(spec.gait, tau, point.tau_start, turned)
    assert np.max(np.abs(on_other_branch - continued)) > 3.0           # the premise: another solution
    q = constraints.configuration_along(spec.gait, tau, point.tau_start, previous, turned)
    np.testing.assert_allclose(q, continued, atol=1e-9)
    assert np.array_equal(constraints.configuration_along(spec.gait, tau, point.tau_start, previous, continued),
                          constraints.configuration_at(spec.gait, tau, point.tau_start, continued))
