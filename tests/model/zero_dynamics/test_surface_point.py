"""Points on the partial zero dynamics surface PZ_v (Zhao (43)) of AMBER2's domains."""

import numpy as np
import pytest

from hzd_cli.errors import SingularDecouplingError
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints
from tests.support.amber2 import amber2, start


def test_point_on_the_intermediate_surface_meets_its_equations():
    _, gait, p0, shares, data = start()
    points = SurfacePoints(amber2())
    hip = p0 + gait.v_hip * shares[0] * data.duration
    x = points.point(1, gait, p0, SurfaceConditions(hip=hip, speed=gait.v_hip), points.seed("stance_heel"))
    robot = amber2().robot
    n = robot.nq
    kin = RobotKinematics(robot, x[:n], x[n:])
    J, _, pos, _ = contact_constraints(kin, amber2().domains[1].contacts)
    assert np.max(np.abs(pos)) < 1e-10                   # heel at the origin, toe on the ground
    assert np.max(np.abs(J @ x[n:])) < 1e-10              # contacts at rest
    state = output_state(kin, gait, gait.outputs_of(1), p0)
    assert max(abs(y.value) for y in state.y2) < 1e-10    # y2 = 0 (Zhao (43), Psi)
    assert max(abs(y.rate) for y in state.y2) < 1e-10     # d y2 = 0 (Phi)
    assert state.velocity.value == pytest.approx(hip, abs=1e-10)
    assert state.velocity.rate == pytest.approx(gait.v_hip, abs=1e-10)


def test_point_with_too_few_conditions_names_the_domain():
    _, gait, p0, _, _ = start()
    points = SurfacePoints(amber2())
    with pytest.raises(SingularDecouplingError, match="post_impact"):
        points.point(0, gait, p0, SurfaceConditions(speed=gait.v_hip), points.seed("stance_heel"))
