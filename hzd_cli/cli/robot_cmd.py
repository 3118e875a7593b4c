"""``hzd robot build`` and ``hzd robot show``."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.robot_build_config import RobotBuildConfig, RobotShowConfig


@hzd.group("robot")
def robot() -> None:
    """Build and inspect robots (URDF plus robot YAML, see docs/robots.md)."""


@stage_command(robot, "build", RobotBuildConfig, "robot", help="""Generate the kneed biped of a subject.

Thigh and calf lengths from the subject file, masses from its body mass by Winter's
fractions (hip 0.678, thigh 0.100, calf with foot 0.061), placed as point masses at the
hip and the segment midpoints (Ames Fig. 1(b)) or by Winter's centres of mass. Writes
<name>.urdf, <name>.yaml (usable as --robot) and a 'robot' artifact.""")
def build(config: RobotBuildConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.robot_build import run_robot_build

    return run_robot_build(config)


@stage_command(robot, "show", RobotShowConfig, "robot", help="""Describe a robot: coordinates, mass, lengths, domain cycles.

Actuation types of the domains follow Zhao et al.'s counting (full, under, over).""")
def show(config: RobotShowConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.robot_build import run_robot_show

    return run_robot_show(config)
