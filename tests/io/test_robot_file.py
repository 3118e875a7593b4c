"""Robot YAML files as read from disk: the optimization's reference and the start gait beside them."""

import pytest

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import load_robot
from tests.support.kneed_biped import robot_files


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
