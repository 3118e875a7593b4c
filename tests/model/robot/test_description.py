"""Robot YAML descriptions: each bad entry a clear error naming the file and the key at fault."""

from pathlib import Path

import pytest
import yaml

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot
from tests.support.amber2 import declared_robot
from tests.support.kneed_biped import robot_files


@pytest.mark.parametrize("edit,expected", [
    (lambda d: d.update(colour="red"), "colour"),
    (lambda d: d["points"].pop("hip"), "hip"),
    (lambda d: d["contacts"]["stance_foot"].update(type="wheel"), "wheel"),
    (lambda d: d["hybrid"]["full"][0]["contacts"].append("stance_hand"), "stance_hand"),
    (lambda d: d["hybrid"]["full"][0].update(guard={"speed": "hip"}), "guard"),
    (lambda d: d.update(sides={"stance": "left", "swing": "left"}), "sides"),
    (lambda d: d.update(optimize={"solver": "snopt"}), "optimize.solver"),
    (lambda d: d.update(optimize={"intervals": [8, 8]}), "optimize.intervals"),
    (lambda d: d.update(optimize={"strike_speed": 0.0}), "optimize.strike_speed"),
    (lambda d: d.update(optimize={"strike_speed": -0.3}), "optimize.strike_speed"),
    (lambda d: d.update(optimize={"strike_speed": "fast"}), "optimize.strike_speed"),
    (lambda d: d.update(optimize={"strike_speed": float("nan")}), "optimize.strike_speed"),
    (lambda d: d.update(optimize={"intervals": 2.5}), "optimize.intervals"),
])
def test_bad_yaml_entries(tmp_path, edit, expected):
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match=expected) as info:
        load_robot(path)
    assert str(path) in str(info.value)


def test_a_strike_speed_in_optimize_is_read_as_a_number(tmp_path):
    path = robot_files(tmp_path, lambda d: d.update(optimize={"strike_speed": 0.3, "intervals": 12}))
    assert load_robot_description(path).optimize == {"strike_speed": 0.3, "intervals": "12"}


def test_declared_output_may_not_shadow_a_builtin(tmp_path: Path):
    with pytest.raises(RobotModelError, match="built-in output") as error:
        declared_robot(tmp_path, {"theta_sk": {"{stance}_knee": 1.0}})
    assert error.value.name == "outputs.theta_sk" and str(error.value.file).endswith("robot.yaml")
    with pytest.raises(RobotModelError, match="no_such_joint") as error:
        declared_robot(tmp_path, {"odd": {"no_such_joint": 1.0}})
    assert error.value.name == "outputs.odd"


def test_a_reset_that_holds_a_contact_not_in_its_domain_is_refused(tmp_path: Path):
    raw = yaml.safe_load((ROBOTS_DIR / "amber2" / "robot.yaml").read_text())
    raw["urdf"] = {"file": str(ROBOTS_DIR / "amber2" / "amber2.urdf")}
    raw.pop("design")
    raw["hybrid"]["multi_domain"][1]["reset"] = {"impact": [], "holds": ["swing_toe"]}
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(RobotModelError, match="holds 'swing_toe'") as error:
        load_robot_description(path)
    assert str(error.value.file).endswith("robot.yaml") and error.value.name == "hybrid.multi_domain[1]"
