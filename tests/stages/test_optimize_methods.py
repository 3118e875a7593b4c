"""The registry of gait problems: each robot's default method, and a method that cannot pose a
robot's problem refused with the reason, from the stage and from the command line."""

from dataclasses import replace
from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.errors import ConfigError
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import robot_yaml_path
from hzd_cli.stages.optimize import OptimizeConfig, with_robot_options
from hzd_cli.stages.optimize_methods import METHODS, method_for
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def _system(robot: str, cycle: str) -> HybridSystem:
    return HybridSystem(RobotChoice.resolve(robot, SUBJECT).build(), cycle)


@pytest.mark.parametrize("robot, cycle, default", [
    ("kneed_biped", "full", "theorem1"), ("kneed_biped", "under", "theorem1"), ("bolt", "under", "theorem1"),
    ("amber2", "multi_domain", "collocation"), ("atrias", "multi_domain", "slip")])
def test_each_robot_gets_the_method_its_reference_and_cycle_call_for(robot, cycle, default):
    assert method_for(None, _system(robot, cycle)).name == default


@pytest.mark.parametrize("name, robot, cycle, reason", [
    ("theorem1", "amber2", "multi_domain", "has 3 domains"), ("theorem1", "atrias", "multi_domain", "not human"),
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


def test_a_robot_yaml_sets_its_own_optimize_options_and_flags_win():
    """Bolt's YAML (``optimize:``) asks for collocation with a torso output on 24 intervals; a
    flag given for an option keeps it, and an option neither gives stays unset."""
    bolt = load_robot_description(robot_yaml_path("bolt"))
    mine = with_robot_options(OptimizeConfig(robot="bolt"), bolt)
    assert (mine.method, mine.intervals) == ("collocation", "24") and "theta_tor" in mine.outputs
    flags = with_robot_options(OptimizeConfig(robot="bolt", method="theorem1", outputs="Y1"), bolt)
    assert (flags.method, flags.outputs, flags.intervals) == ("theorem1", "Y1", "24")
    kneed = with_robot_options(OptimizeConfig(), load_robot_description(robot_yaml_path("kneed_biped")))
    assert (kneed.method, kneed.outputs, kneed.intervals, kneed.strike_speed) == (None, None, None, None)


def test_a_strike_speed_from_the_robot_yaml_reaches_the_transcription_and_the_flag_wins(monkeypatch):
    """``optimize.strike_speed`` becomes the option where ``--strike-speed`` is not given, and the
    collocation stage hands it to the transcription's settings (it bounds the strike there)."""
    bolt = load_robot_description(robot_yaml_path("bolt"))
    yaml_speed = replace(bolt, optimize={**bolt.optimize, "strike_speed": 0.25})
    assert with_robot_options(OptimizeConfig(robot="bolt"), yaml_speed).strike_speed == 0.25
    assert with_robot_options(OptimizeConfig(robot="bolt", strike_speed=0.5), yaml_speed).strike_speed == 0.5
    import hzd_cli.stages.optimize_collocation as stage

    seen = {}

    def stop(system, reference, settings, options, guess, same_cost=True, stall_iterations=40):
        seen["strike_speed"] = settings.strike_speed
        raise RuntimeError("stopped before solving")

    monkeypatch.setattr(stage, "search_gait", stop)
    config = replace(with_robot_options(OptimizeConfig(robot="bolt", subject=SUBJECT), yaml_speed), actuation="under")
    choice = RobotChoice.resolve("bolt", SUBJECT)
    system = HybridSystem(choice.build(), "under")
    with pytest.raises(RuntimeError, match="stopped"):
        stage.run_collocation(config, choice, system)
    assert seen["strike_speed"] == 0.25


def test_an_unknown_method_in_a_robot_yaml_names_the_file_and_key():
    bolt = load_robot_description(robot_yaml_path("bolt"))
    with pytest.raises(ConfigError, match="optimize.method") as info:
        with_robot_options(OptimizeConfig(robot="bolt"), replace(bolt, optimize={"method": "snopt"}))
    assert "bolt/robot.yaml" in str(info.value) and "snopt" in str(info.value)


def test_a_robot_with_one_cycle_runs_it_under_its_own_name(monkeypatch):
    """Bolt has only 'under': the method sees that name, not the 'full' default, so its artifact
    names a cycle the robot has (a Theorem-1 gait of Bolt once said 'full', which simulate refused)."""
    import hzd_cli.stages.optimize as stage

    class Recorder:
        def run(self, config, choice, system):
            return config, system

    monkeypatch.setattr(stage, "method_for", lambda name, system: Recorder())
    config, system = stage.run_optimize(OptimizeConfig(robot="bolt", subject=SUBJECT))
    assert config.actuation == system.variant == "under"


def test_amber2_is_designed_by_collocation_from_a_given_start_or_its_fit(monkeypatch):
    """AMBER2 is designed by collocation: from its fit with ``--from-scratch`` (without it, from the
    YAML's ``design:``, tests/stages/test_optimize_collocation.py), from a gait named by ``--start``.
    Its shipped HIO gait is a gait, not a start: the YAML names no ``start:``."""
    import hzd_cli.stages.optimize_collocation as stage
    from hzd_cli.stages.optimize import run_optimize
    from hzd_cli.stages.optimize_inputs import warm_start
    from tests.support.amber2 import SHIPPED_GAIT, amber2

    starts = []

    def stop(system, reference, settings, options, guess, same_cost=True, stall_iterations=40):
        starts.append(guess)
        raise RuntimeError("stopped before solving")

    monkeypatch.setattr(stage, "search_gait", stop)
    description = amber2().robot.description
    assert with_robot_options(OptimizeConfig(robot="amber2"), description).method == "collocation"
    for start in (None, SHIPPED_GAIT):
        with pytest.raises(RuntimeError, match="stopped"):
            run_optimize(OptimizeConfig(robot="amber2", workers=1, start=start, from_scratch=start is None))
    assert starts[0] is None and starts[1] is not None
    assert description.start is None and warm_start(OptimizeConfig(robot="amber2"), amber2()) is None
