"""``hzd robot build`` and ``hzd robot show``."""



from hzd_cli.cli.command import stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.robot_build import (
    RobotBuildConfig,
    RobotShowConfig,
    run_robot_build,
    run_robot_show,
)


@hzd.group("robot")
def robot() -> None:
    """Build and inspect robots (URDF plus robot YAML, see docs/robots.md)."""


stage_command(robot, "build", RobotBuildConfig, "robot", help="""Generate the kneed biped of a subject.

Thigh and calf lengths from the subject file, masses from its body mass by Winter's
fractions (hip 0.678, thigh 0.100, calf with foot 0.061), placed as point masses at the
hip and the segment midpoints (Ames Fig. 1(b)) or by Winter's centres of mass. Writes
<name>.urdf, <name>.yaml (usable as --robot) and a 'robot' artifact.""")(run_robot_build)

stage_command(robot, "show", RobotShowConfig, "robot", help="""Describe a robot: coordinates, mass, lengths, domain cycles.

Actuation types of the domains follow Zhao et al.'s counting (full, under, over).""")(run_robot_show)


