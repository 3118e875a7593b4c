"""The restricted Poincare map of the hybrid zero dynamics (Ames 2011 Sect. 6) against simulation."""

import dataclasses

import pytest

from hzd_cli.io.gait_file import load_gait
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import (
    HybridZeroDynamics,
    angular_momentum_about,
)
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints


def test_restricted_poincare_map_matches_simulation(optimized):
    """zeta at the end of an under-actuated step equals delta^2 zeta- + W (a quadrature) to 1e-4, and the step
    lasts the map's duration (another quadrature, of dt = a / L dtau)."""
    _, path = optimized
    spec = load_gait(path)
    system = HybridSystem(spec.robot.build(), "under")
    constraints = PHZDConstraints(system)
    point = constraints.point(spec.gait)
    point = dataclasses.replace(point, v_minus=1.6 * point.v_minus)     # fast enough to finish the step
    point = dataclasses.replace(point, v_plus=system.reset(0, point.q_minus, point.v_minus)[1])
    r = HybridZeroDynamics(system, constraints).restricted_map(spec.gait, point)
    assert r.zeta_min > 0
    loop = ClosedLoop(system, spec.gait.with_tau_offset(point.tau_start), 20.0)
    run = Simulator(loop, Tolerances(1e-11, 1e-11)).run(point.x_minus, 1, record=False, check=False)
    x = run.step_ends[0]
    robot, n = system.robot, system.robot.nq
    zeta_end = 0.5 * angular_momentum_about(robot, x[:n], x[n:], robot.point_position(x[:n], "stance_ankle")) ** 2
    assert zeta_end == pytest.approx(r.eigenvalue * r.zeta_minus + r.work, rel=1e-4)
    assert run.step_times()[0] == pytest.approx(r.duration, rel=1e-4)
    assert r.duration > 1.05 * point.tau_end       # the hip slows: the step takes longer than tau_end
