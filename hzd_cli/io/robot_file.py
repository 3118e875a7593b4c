"""Robot YAML files (format in docs/robots.md): read, check, resolve."""

from __future__ import annotations

from pathlib import Path

from hzd_cli.errors import ConfigError, RobotModelError
from hzd_cli.io.config import load_yaml
from hzd_cli.model.robot.description import RobotDescription, parse_robot_description


def load_robot_description(path: Path | str) -> RobotDescription:
    """Read and check a robot YAML file (its start gait and design, if named, must exist beside it)."""
    p = Path(path)
    try:
        raw = load_yaml(p)
    except ConfigError as error:
        raise RobotModelError(f"not a usable robot YAML file ({error.message})", file=p) from error
    description = parse_robot_description(raw, p)
    if description.start is not None and not description.start.is_file():
        raise RobotModelError(f"the start gait '{raw['start']}' does not exist beside the YAML", file=p,
                              name="start")
    if description.design is not None and not description.design.is_file():
        raise RobotModelError(f"the design '{raw['design']}' does not exist beside the YAML", file=p, name="design")
    return description
