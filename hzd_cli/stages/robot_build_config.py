"""Options of ``hzd robot build`` and ``hzd robot show``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class RobotBuildConfig:
    """Options of ``hzd robot build``."""

    subject: Path | None = setting(None, "Subject file whose segment lengths (and mass) define the kneed biped.",
                                   metavar="SUBJECT.csv")
    params: str | None = setting(None, "A published parameter set instead (ames_s1..3, jiang_s1..9, jiang_mean).")
    placement: str = setting("ames", "Mass placement: point masses at the midpoints (Ames) or Winter's centres of "
                             "mass and radii of gyration.", choices=("ames", "winter"))
    output: Path = setting(Path("out/robots"), "Folder for <name>.urdf, <name>.yaml and <name>.robot.h5.", short="-o",
                           metavar="DIR")


@dataclass
class RobotShowConfig:
    """Options of ``hzd robot show``."""

    robot: str = setting(help="Shipped robot name, robot YAML or URDF.", positional=True, metavar="ROBOT")
    subject: Path | None = setting(None, "Subject file (for a generated robot).", metavar="SUBJECT.csv")
    params: str | None = setting(None, "Published parameter set (for a generated robot).")
    placement: str = setting("ames", "Mass placement of a generated kneed biped.", choices=("ames", "winter"))
