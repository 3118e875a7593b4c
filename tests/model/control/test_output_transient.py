"""The closed-form output transient of a domain entered off the zero dynamics surface, against the
closed loop integrated on AMBER2."""

import numpy as np
import pytest

from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints
from tests.support.amber2 import amber2, flow_to_hip, start


def test_output_transient_is_the_state_the_closed_loop_reaches():
    """From an entry off PZ (y1, y2 and dy2 all nonzero) the intermediate domain's closed loop,
    integrated, reaches at a hip position the state that OutputTransient's closed form and the
    surface point with those outputs give."""
    from hzd_cli.model.control.output_transient import OutputTransient
    _, gait, p0, shares, data = start()
    system, n = amber2(), amber2().robot.nq
    points = SurfacePoints(system)
    hip0 = p0 + gait.v_hip * shares[1] * data.duration
    x0 = points.point(1, gait, p0, SurfaceConditions(hip=hip0, speed=gait.v_hip - 0.08, y2=(0.01, -0.02, 0.0, 0.005,
                                                                                              0.0),
                                                     dy2=(0.05, 0.0, -0.1, 0.0, 0.08)), points.seed("stance_heel"))
    loop = ClosedLoop(system, gait, 10.0)
    entry = loop.evaluate(1, x0, p0, None).outputs
    controller = loop.controllers[1]
    transient = OutputTransient(hip0, entry.velocity.rate - gait.v_hip, np.array([y.value for y in entry.y2]),
                                np.array([y.rate for y in entry.y2]), gait.v_hip, controller.y1_gain,
                                controller.epsilon)
    assert transient.y1 == pytest.approx(-0.08, abs=1e-9)
    hip_end = hip0 + 0.06
    simulated = flow_to_hip(loop, 1, x0, p0, hip_end)
    t = transient.time_at_hip(hip_end, "intermediate")
    y2, dy2 = transient.outputs_at(t)
    built = points.point(1, gait, p0, SurfaceConditions(hip=hip_end, speed=transient.speed_at(t), y2=tuple(y2),
                                                        dy2=tuple(dy2)), x0[:n])
    assert np.max(np.abs(built - simulated)) < 1e-7
