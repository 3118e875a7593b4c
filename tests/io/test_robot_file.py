"""Robot YAML files as read from disk: the optimization's reference, the start gait and the design beside them."""

import pytest

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import load_robot
from tests.support.kneed_biped import robot_files


@pytest.mark.parametrize("key, value, words", [("reference", "pendulum", "unknown reference 'pendulum'"),
                                               ("start", "no_such_gait.yaml", "does not exist"),
                                               ("design", "no_such_design.yaml", "does not exist")])
def test_reference_start_and_design_are_checked(tmp_path, key, value, words):
    """The optimization's reference (human or slip), the shipped start gait and the design: errors name file and
    key."""
    def edit(d):
        d[key] = value
    path = robot_files(tmp_path, edit)
    with pytest.raises(RobotModelError, match=words) as info:
        load_robot(path)
    assert key in str(info.value) and str(path) in str(info.value)
