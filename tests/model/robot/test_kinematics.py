"""Robot kinematics: segment pitches, point and centre-of-mass jets against finite differences, and
robot-declared linear outputs."""

from pathlib import Path

import numpy as np
import pytest

from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.amber2 import declared_robot
from tests.support.shipped_robots import ROBOTS, finite_difference_check, robot


def test_pitches_are_counter_clockwise_positive():
    """Segment pitches from the points against the joint coordinates and their URDF axes."""
    rng = np.random.default_rng(5)
    for name, thigh, shank in (("amber2", (1, "left_hip"), (1, "left_hip", -1, "left_knee")),
                               ("atrias", (1, "left_thigh"), (1, "left_thigh", 1, "left_lower_leg")),
                               ("bolt", (-1, "FL_HFE"), (-1, "FL_HFE", -1, "FL_KFE"))):
        r = robot(name)
        q = rng.uniform(-0.4, 0.4, r.nq)
        kin = RobotKinematics(r, q, np.zeros(r.nv))

        def expected(terms):
            return q[2] + sum(s * q[r.coordinate_index(j)] for s, j in zip(terms[::2], terms[1::2]))
        assert kin.pitch("stance_thigh").value == pytest.approx(expected(thigh), abs=1e-12)
        assert kin.pitch("stance_shank").value == pytest.approx(expected(shank), abs=1e-12)
        if "torso" in r.description.segments:
            assert kin.pitch("torso").value == pytest.approx(q[2], abs=1e-12)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_point_jacobians_match_finite_differences(name):
    r = robot(name)
    for role in r.point_frames:
        for axis in (0, 1):
            finite_difference_check(r, lambda q: r.point_position(q, role)[axis],
                                    lambda kin: kin.point(role)[axis])


def test_center_of_mass_jet_matches_finite_differences(biped):
    rng = np.random.default_rng(9)
    q0, v0, a0 = rng.uniform(-0.5, 0.5, 6), rng.normal(size=6), rng.normal(size=6)
    com = lambda q: np.array([c.value for c in RobotKinematics(biped, q, np.zeros(6)).center_of_mass()])  # noqa
    jets = RobotKinematics(biped, q0, v0).center_of_mass()
    J = np.stack([j.J for j in jets])
    h = 1e-6
    np.testing.assert_allclose(J, np.stack([(com(q0 + h * e) - com(q0 - h * e)) / (2 * h) for e in np.eye(6)], 1),
                               atol=1e-8)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (com(path(hh)) - 2 * com(path(0.0)) + com(path(-hh))) / hh**2
    np.testing.assert_allclose(J @ a0 + np.array([j.drift for j in jets]), accel, atol=1e-5)


def test_robot_declared_linear_output_is_c_q(tmp_path: Path):
    robot = declared_robot(tmp_path, {"leg_sum": {"{stance}_hip": 0.5, "{stance}_knee": 0.5}})
    rng = np.random.default_rng(3)
    q, v = rng.normal(size=robot.nq) * 0.3, rng.normal(size=robot.nv)
    jet = output("leg_sum")(RobotKinematics(robot, q, v))
    i, k = robot.coordinate_index("left_hip"), robot.coordinate_index("left_knee")
    assert jet.value == pytest.approx(0.5 * (q[i] + q[k]))
    assert jet.rate == pytest.approx(0.5 * (v[i] + v[k]))
    assert jet.drift == 0.0 and np.count_nonzero(jet.J) == 2
