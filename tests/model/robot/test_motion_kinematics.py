"""MotionKinematics: Taylor jets of points, pitches, outputs, centre of mass and contact rows.

Two independent checks on every shipped robot (and AMBER2 with flat toe contacts):
the jets agree with RobotKinematics' Jets (value, J, rate, drift = acc - J a), and their
state derivatives (J, rate_q, acc_q, acc_v) are central differences of RobotKinematics'
plain values y(q), J(q) v and J(q) a + drift(q, v), which come from Pinocchio's
composite-base model without any derivative algorithm.
"""

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import ROBOTS_DIR
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.outputs.definitions import DECLARED, OUTPUTS, output
from hzd_cli.model.outputs.taylor_jet import apply
from hzd_cli.model.robot.derivative_model import derivative_model
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.motion_kinematics import MotionKinematics
from tests.support.derivative_checks import (
    ROBOT_NAMES,
    central_difference,
    check,
    random_state,
    robot_named,
)


def output_names(robot) -> list[str]:
    """The outputs defined on a robot (those whose segments it has), declared ones included."""
    kin = RobotKinematics(robot, robot.neutral, np.zeros(robot.nv))
    names = []
    for name in [*OUTPUTS, *(n for n in DECLARED if n in robot.description.outputs)]:
        try:
            output(name)(kin)
        except KeyError:
            continue
        names.append(name)
    return names


def jets(kin, robot, names):
    """The outputs, every point's x and z and the centre of mass's x and z, as a list of jets."""
    points = [c for role in robot.point_frames for c in kin.point(role)]
    return [output(n)(kin) for n in names] + points + list(kin.center_of_mass())


def plain(robot, names, q, v, a):
    """(values, rates, accelerations) from RobotKinematics' Jets: no derivative algorithm."""
    found = jets(RobotKinematics(robot, q, v), robot, names)
    return (np.array([j.value for j in found]), np.array([j.rate for j in found]),
            np.array([j.J @ a + j.drift for j in found]))


@pytest.fixture(params=ROBOT_NAMES)
def name(request):
    return request.param


def test_chain_base_model_reproduces_the_robot(name):
    robot = robot_named(name)
    dm = derivative_model(robot)
    q, v, a = random_state(robot, 11)
    np.testing.assert_allclose(pin.rnea(dm.model, dm.model.createData(), q, v, a),
                               pin.rnea(robot.model, robot.model.createData(), q, v, a), rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(pin.crba(dm.model, dm.model.createData(), q),
                               pin.crba(robot.model, robot.model.createData(), q), rtol=1e-12, atol=1e-12)
    ours, theirs = dm.model.createData(), robot.model.createData()
    pin.framesForwardKinematics(dm.model, ours, q)
    pin.framesForwardKinematics(robot.model, theirs, q)
    for role, fid in dm.frames.items():
        np.testing.assert_allclose(ours.oMf[fid].homogeneous, theirs.oMf[robot.point_frames[role]].homogeneous,
                                   atol=1e-13)


@pytest.mark.parametrize("seed", [0, 1])
def test_jets_agree_with_robot_kinematics(name, seed):
    robot = robot_named(name)
    names = output_names(robot)
    q, v, a = random_state(robot, seed)
    for ours, theirs in zip(jets(MotionKinematics(robot, q, v, a), robot, names),
                            jets(RobotKinematics(robot, q, v), robot, names)):
        assert abs(ours.value - theirs.value) < 1e-12
        np.testing.assert_allclose(ours.J, theirs.J, atol=1e-12)
        assert abs(ours.rate - theirs.rate) < 1e-11
        assert abs(ours.drift(a) - theirs.drift) < 1e-10 * max(1.0, abs(theirs.drift))


@pytest.mark.parametrize("seed", [0, 1])
def test_jet_derivatives_match_central_differences(name, seed):
    robot = robot_named(name)
    names = output_names(robot)
    labels = names + [f"{role}.{c}" for role in robot.point_frames for c in "xz"] + ["com.x", "com.z"]
    q, v, a = random_state(robot, seed)
    found = jets(MotionKinematics(robot, q, v, a), robot, names)
    references = {"J": central_difference(lambda x: plain(robot, names, x, v, a)[0], q),
                  "rate_q": central_difference(lambda x: plain(robot, names, x, v, a)[1], q),
                  "acc_q": central_difference(lambda x: plain(robot, names, x, v, a)[2], q),
                  "acc_v": central_difference(lambda x: plain(robot, names, q, x, a)[2], v)}
    for field, fd in references.items():      # row by row, so that a small row is not hidden by the others
        for label, jet, row in zip(labels, found, fd):
            check(f"{name} {label} {field}", getattr(jet, field), row)


def plain_contacts(robot, contacts, q, v, a):
    J, drift, position, _ = contact_constraints(RobotKinematics(robot, q, v), contacts)
    return position, J @ v, J @ a + drift


@pytest.mark.parametrize("seed", [0, 1])
def test_contact_terms_match_contact_constraints_and_central_differences(name, seed):
    robot = robot_named(name)
    contacts = tuple(robot.description.contacts)          # every contact of the robot at once
    q, v, a = random_state(robot, seed)
    terms = MotionKinematics(robot, q, v, a).contact_terms(contacts)
    J, drift, position, rows = contact_constraints(RobotKinematics(robot, q, v), contacts)
    assert terms.rows == rows
    np.testing.assert_allclose(terms.position, position, atol=1e-13)
    np.testing.assert_allclose(terms.jacobian, J, atol=1e-13)
    np.testing.assert_allclose(terms.velocity, J @ v, atol=1e-12)
    np.testing.assert_allclose(terms.acceleration, J @ a + drift, atol=1e-10)
    check(f"{name} contacts Jc", terms.jacobian,
          central_difference(lambda x: plain_contacts(robot, contacts, x, v, a)[0], q))
    check(f"{name} contacts d(Jc v)/dq", terms.velocity_q,
          central_difference(lambda x: plain_contacts(robot, contacts, x, v, a)[1], q))
    check(f"{name} contacts d(Jc a + Jcdot v)/dq", terms.acceleration_q,
          central_difference(lambda x: plain_contacts(robot, contacts, x, v, a)[2], q))
    check(f"{name} contacts d(Jc a + Jcdot v)/dv", terms.acceleration_v,
          central_difference(lambda x: plain_contacts(robot, contacts, q, x, a)[2], v))


def test_virtual_constraints_of_the_shipped_amber2_gait():
    """y2 = y_a(q) - y_d(tau(q)) of Ames (16) as Taylor jets: apply() with the walking function's
    value and three time derivatives (d3) against controller.output_state's Jets and central
    differences of their rates and accelerations."""
    robot = robot_named("amber2")
    gait = load_gait(ROBOTS_DIR / "amber2" / "gait_subject_mean.yaml").gait
    names, p0 = gait.outputs, -0.15
    q, v, a = random_state(robot, 4)

    def taylor(q, v, a):
        kin = MotionKinematics(robot, q, v, a)
        tau = (output(gait.velocity_output)(kin) - p0) * (1.0 / gait.v_hip)
        result = []
        for n in names:
            f, alpha = gait.function(n), gait.params[n]
            t = tau.value
            result.append(output(n)(kin) - apply(tau, f.value(t, alpha), f.d1(t, alpha), f.d2(t, alpha),
                                                 f.d3(t, alpha)))
        return result

    def reference(q, v):
        return output_state(RobotKinematics(robot, q, v), gait, names, p0).y2

    found = taylor(q, v, a)
    for ours, theirs in zip(found, reference(q, v)):
        assert abs(ours.value - theirs.value) < 1e-12 and abs(ours.rate - theirs.rate) < 1e-11
        np.testing.assert_allclose(ours.J, theirs.J, atol=1e-12)
        assert abs(ours.drift(a) - theirs.drift) < 1e-10 * max(1.0, abs(theirs.drift))
    rates = lambda q_, v_: np.array([y.rate for y in reference(q_, v_)])                     # noqa: E731
    accelerations = lambda q_, v_: np.array([y.J @ a + y.drift for y in reference(q_, v_)])  # noqa: E731
    for i, n in enumerate(names):
        check(f"amber2 y2 {n} rate_q", found[i].rate_q, central_difference(lambda x: rates(x, v), q)[i])
        check(f"amber2 y2 {n} acc_q", found[i].acc_q, central_difference(lambda x: accelerations(x, v), q)[i])
        check(f"amber2 y2 {n} acc_v", found[i].acc_v, central_difference(lambda x: accelerations(q, x), v)[i])
