"""Loading robots: a URDF with its YAML beside it, generated robots, unknown names."""

import pytest

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import load_robot
from tests.support.kneed_biped import robot_files


def test_a_urdf_with_its_yaml_loads(tmp_path):
    robot = load_robot(robot_files(tmp_path).with_suffix(".urdf"))
    assert robot.nq == 6


def test_generated_robot_needs_parameters():
    with pytest.raises(RobotModelError, match="--subject"):
        load_robot("kneed_biped")


def test_unknown_robot_name():
    with pytest.raises(RobotModelError, match="shipped robots"):
        load_robot("wall-e")
