"""The robot model built from URDF and YAML: relabelling (Ames (8)) and the errors that name what
the files lack."""

import numpy as np
import pytest

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.outputs.definitions import OUTPUTS
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.kneed_biped import robot_files


def test_relabelling_twice_is_the_identity_and_swaps_the_legs(biped):
    R = biped.relabel
    np.testing.assert_array_equal(R @ R, np.eye(biped.nq))
    rng = np.random.default_rng(1)
    q = rng.uniform(-0.5, 0.5, biped.nq)
    kin, kin_r = RobotKinematics(biped, q, np.zeros(6)), RobotKinematics(biped, R @ q, np.zeros(6))
    assert kin_r.pitch("stance_thigh").value == pytest.approx(kin.pitch("swing_thigh").value, abs=1e-14)
    assert kin_r.pitch("swing_shank").value == pytest.approx(kin.pitch("stance_shank").value, abs=1e-14)


def test_relabelling_matrix_in_ames_coordinates_is_equation_8(biped):
    """theta(R q) = R_8 theta(q) with theta = (theta_sf, theta_sk, theta_hip, theta_nsk)."""
    R8 = np.array([[1, 1, -1, -1], [0, 0, 0, 1], [0, 0, -1, 0], [0, 1, 0, 0]], dtype=float)
    names = ("theta_sf", "theta_sk", "theta_hip", "theta_nsk")
    rng = np.random.default_rng(2)
    for _ in range(3):
        q = rng.uniform(-0.6, 0.6, biped.nq)
        theta = np.array([OUTPUTS[n](RobotKinematics(biped, q, np.zeros(6))).value for n in names])
        theta_r = np.array([OUTPUTS[n](RobotKinematics(biped, biped.relabel @ q, np.zeros(6))).value for n in names])
        np.testing.assert_allclose(theta_r, R8 @ theta, atol=1e-13)


def test_missing_frame_is_named(tmp_path):
    path = robot_files(tmp_path, urdf_edit=lambda u: u.replace("right_foot", "right_toe"))
    with pytest.raises(RobotModelError, match="right_foot") as info:
        load_robot(path)
    assert str(path) in str(info.value)


def test_unknown_joint_in_yaml_is_named(tmp_path):
    def edit(d):
        d["actuators"]["swing_knee"]["joint"] = "right_kneee"
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match="right_kneee") as info:
        load_robot(path)
    assert "actuators.swing_knee" in str(info.value) and str(path) in str(info.value)


def test_relabelling_that_is_not_a_signed_permutation(tmp_path):
    def edit(d):
        d["relabel"]["swap"].append(["{stance}_knee", "{swing}_thigh_pitch"])
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match="not a permutation with signs"):
        load_robot(path)


def test_relabelling_whose_square_is_not_the_identity(tmp_path):
    def edit(d):
        d["relabel"]["negate"] = ["{stance}_knee"]
    with pytest.raises(RobotModelError, match="twice is not the identity"):
        load_robot(robot_files(tmp_path, edit))
