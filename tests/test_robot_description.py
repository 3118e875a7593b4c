"""Robot YAML and URDF problems: each a clear error naming the file and the name at fault."""

import pytest
import yaml

from hzd_cli.errors import RobotModelError
from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.robot.kneed_biped import kneed_biped_urdf


def robot_files(tmp_path, edit=None, urdf_edit=None):
    """A copy of the kneed biped as a URDF file plus YAML, with optional edits."""
    urdf = kneed_biped_urdf(published_parameters("ames_s1"))
    if urdf_edit:
        urdf = urdf_edit(urdf)
    (tmp_path / "biped.urdf").write_text(urdf)
    desc = yaml.safe_load((ROBOTS_DIR / "kneed_biped" / "robot.yaml").read_text())
    desc["urdf"] = {"file": "biped.urdf"}
    if edit:
        edit(desc)
    path = tmp_path / "biped.yaml"
    path.write_text(yaml.safe_dump(desc))
    return path


def test_a_urdf_with_its_yaml_loads(tmp_path):
    robot = load_robot(robot_files(tmp_path).with_suffix(".urdf"))
    assert robot.nq == 6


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


@pytest.mark.parametrize("edit,expected", [
    (lambda d: d.update(colour="red"), "colour"),
    (lambda d: d["points"].pop("hip"), "hip"),
    (lambda d: d["contacts"]["stance_foot"].update(type="wheel"), "wheel"),
    (lambda d: d["hybrid"]["full"][0]["contacts"].append("stance_hand"), "stance_hand"),
    (lambda d: d["hybrid"]["full"][0].update(guard={"speed": "hip"}), "guard"),
    (lambda d: d.update(sides={"stance": "left", "swing": "left"}), "sides"),
])
def test_bad_yaml_entries(tmp_path, edit, expected):
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match=expected) as info:
        load_robot(path)
    assert str(path) in str(info.value)


def test_impact_that_the_next_domain_does_not_hold(tmp_path):
    def edit(d):
        d["hybrid"]["full"][0]["reset"]["relabel"] = False
    robot = load_robot(robot_files(tmp_path, edit))
    with pytest.raises(RobotModelError, match="does not hold"):
        HybridSystem(robot, "full")


def test_generated_robot_needs_parameters():
    with pytest.raises(RobotModelError, match="--subject"):
        load_robot("kneed_biped")


def test_unknown_robot_name():
    with pytest.raises(RobotModelError, match="shipped robots"):
        load_robot("wall-e")


@pytest.mark.parametrize("key, value, words", [("reference", "pendulum", "unknown reference 'pendulum'"),
                                               ("start", "no_such_gait.yaml", "does not exist")])
def test_reference_and_start_are_checked(tmp_path, key, value, words):
    """The optimization's reference (human or slip) and the shipped start gait: errors name file and key."""
    def edit(d):
        d[key] = value
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match=words) as info:
        load_robot(path)
    assert key in str(info.value) and str(path) in str(info.value)
