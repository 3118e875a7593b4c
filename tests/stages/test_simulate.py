"""The simulate stage's perturbed start on a robot with loop closures."""

import numpy as np

from hzd_cli.io.gait_file import load_gait
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.paths import REPO

SHIPPED = REPO / "robots" / "atrias" / "gait_slip.yaml"


def test_a_perturbed_start_keeps_the_loop_closures():
    """simulate --perturb on a link of a four-bar leg: the state is projected back onto the closures,
    the stance contact and the guard (the flow keeps closures only at the acceleration level, so a
    violation would stay forever: measured, a walk from a 1e-6 violation had not converged after 60 steps)."""
    from hzd_cli.model.stability.poincare import Chart, section_point
    from hzd_cli.stages.simulate import closed_loop_of, perturbed, start_state
    spec = load_gait(SHIPPED)
    loop = closed_loop_of(spec, None)
    x_star = start_state(spec, loop)
    x = perturbed(loop, x_star, ["left_thigh=1e-3", "base_pitch_dot=1e-2"])
    last = loop.system.domains[-1]
    _, err = Chart.at(loop.robot, last.contacts, x_star, section_point(last))._position_constraints(x[:loop.robot.nq])
    assert np.max(np.abs(err)) < 1e-12                            # closures, stance foot, guard height
    Jv, *_ = contact_constraints(RobotKinematics(loop.robot, x[:loop.robot.nq], x[loop.robot.nq:]), last.contacts)
    assert np.max(np.abs(Jv @ x[loop.robot.nq:])) < 1e-10
    assert np.max(np.abs(x - x_star)) > 5e-4                      # and still perturbed
