"""Output definitions: Jacobians and drifts against finite differences on the kneed biped and the
shipped robots, and theta_sa on human data and on AMBER2."""

import numpy as np
import pytest

from hzd_cli.model.outputs.definitions import OUTPUTS
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.paths import REPO
from tests.support.shipped_robots import ROBOTS, finite_difference_check, robot

#: Outputs the point-foot biped can evaluate (the others need feet or a torso).
BIPED_OUTPUTS = sorted(n for n in OUTPUTS if n not in ("theta_nsf", "theta_sa", "theta_tor"))


@pytest.mark.parametrize("name", BIPED_OUTPUTS)
def test_output_jacobians_and_drifts_match_finite_differences(biped, name):
    rng = np.random.default_rng(7)
    q0, v0, a0 = rng.uniform(-0.5, 0.5, 6), rng.normal(size=6), rng.normal(size=6)
    q0[1] = 0.9
    f = lambda q: OUTPUTS[name](RobotKinematics(biped, q, np.zeros(6))).value  # noqa: E731
    jet = OUTPUTS[name](RobotKinematics(biped, q0, v0))
    h = 1e-6
    fd = np.array([(f(q0 + h * e) - f(q0 - h * e)) / (2 * h) for e in np.eye(6)])
    np.testing.assert_allclose(jet.J, fd, atol=1e-7)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (f(path(hh)) - 2 * f(path(0.0)) + f(path(-hh))) / hh**2
    assert jet.J @ a0 + jet.drift == pytest.approx(accel, abs=1e-5)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_output_jacobians_match_finite_differences(name):
    r = robot(name)
    zero = np.zeros(r.nv)
    segments = set(r.description.segments) | set(r.description.feet)
    needs = {"theta_nsf": {"swing_foot"}, "theta_sa": {"stance_foot"}, "theta_tor": {"torso"}}
    usable = [o for o in OUTPUTS if needs.get(o, set()) <= segments]
    for output in usable:
        finite_difference_check(r, lambda q: OUTPUTS[output](RobotKinematics(r, q, zero)).value,
                                lambda kin: OUTPUTS[output](kin))


def test_stance_ankle_output_is_one_more_definition_on_human_and_robot():
    """theta_sa (Zhao Ex. 9) evaluates on the human data (foot and shank pitches) and on AMBER2 with jets."""
    from hzd_cli.io.robot_library import load_robot
    from hzd_cli.io.subject_csv import read_subject_csv
    from hzd_cli.model.outputs.definitions import output
    from hzd_cli.model.outputs.human_kinematics import HumanKinematics
    from hzd_cli.model.robot.kinematics import RobotKinematics
    subject = read_subject_csv(REPO / "data" / "subject1.csv")
    human = output("theta_sa")(HumanKinematics.of_subject(subject))
    np.testing.assert_allclose(human, subject.angles["stance_foot_pitch"] - subject.angles["theta_sf"])
    amber = load_robot("amber2")
    q = amber.configuration(amber.description.guard_seed)
    jet = output("theta_sa")(RobotKinematics(amber, q, np.zeros(amber.nv)))
    h = 1e-6
    fd = [(output("theta_sa")(RobotKinematics(amber, q + h * e, np.zeros(amber.nv))).value
           - output("theta_sa")(RobotKinematics(amber, q - h * e, np.zeros(amber.nv))).value) / (2 * h)
          for e in np.eye(amber.nq)]
    np.testing.assert_allclose(jet.J, fd, atol=1e-8)
