"""The pivot zero dynamics of AMBER2's pre-impact domain in closed form, against the ODE."""

import numpy as np

from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.pivot_zero_dynamics import PivotZeroDynamics
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints
from tests.support.amber2 import amber2, flow_to_hip, start


def test_pivot_zero_dynamics_quadrature_equals_the_simulated_domain():
    """v- in closed form (angular momentum about the toe, a quadrature in tau) against the ODE."""
    _, gait, p0, shares, data = start()
    system = amber2()
    n = system.robot.nq
    points = SurfacePoints(system)
    hip0 = p0 + gait.v_hip * shares[0] * data.duration
    x_start = points.point(2, gait, p0, SurfaceConditions(hip=hip0, speed=gait.v_hip), points.seed("stance_toe"))
    hip_end = p0 + gait.v_hip * 0.45
    sweep = PivotZeroDynamics(system, 2).sweep(gait, p0, x_start[:n], 1.0, hip_end, np.linspace(0.0, 1.0, 5))
    simulated = flow_to_hip(ClosedLoop(system, gait, 20.0), 2, x_start, p0, hip_end)
    assert np.max(np.abs(simulated[:n] - sweep.x_end[:n])) < 1e-9
    assert np.max(np.abs(simulated[n:] - sweep.x_end[n:])) < 1e-8
    assert 0.0 < sweep.zeta_min <= sweep.zeta_start
