"""The registry of gait problems: each robot's default method, and a method that cannot pose a
robot's problem refused with the reason, from the stage and from the command line."""

from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.stages.optimize_methods import METHODS, method_for
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def _system(robot: str, cycle: str) -> HybridSystem:
    return HybridSystem(RobotChoice.resolve(robot, SUBJECT).build(), cycle)


@pytest.mark.parametrize("robot, cycle, default", [
    ("kneed_biped", "full", "theorem1"), ("kneed_biped", "under", "theorem1"), ("bolt", "under", "theorem1"),
    ("amber2", "multi_domain", "hio"), ("atrias", "multi_domain", "slip")])
def test_each_robot_gets_the_method_its_reference_and_cycle_call_for(robot, cycle, default):
    assert method_for(None, _system(robot, cycle)).name == default


@pytest.mark.parametrize("name, robot, cycle, reason", [
    ("theorem1", "amber2", "multi_domain", "has 3 domains"), ("hio", "kneed_biped", "full", "has one domain"),
    ("slip", "amber2", "multi_domain", "not 'slip'"), ("collocation", "atrias", "multi_domain", "'slip'")])
def test_a_method_that_cannot_pose_the_problem_says_why(name, robot, cycle, reason):
    with pytest.raises(ValueError, match=reason):
        method_for(name, _system(robot, cycle))


def test_collocation_applies_to_every_human_reference_cycle():
    for robot, cycle in [("kneed_biped", "under"), ("amber2", "multi_domain"), ("bolt", "under")]:
        assert METHODS["collocation"].applies(_system(robot, cycle)) is None


def test_the_command_refuses_a_method_for_the_wrong_robot_before_any_work(tmp_path: Path):
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "amber2", "--method", "theorem1", "-o", str(out)])
    assert result.exit_code != 0
    assert "method" in result.output and "3 domains" in result.output
    assert "Traceback" not in result.output and not out.exists()
