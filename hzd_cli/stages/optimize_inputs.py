"""What ``hzd optimize`` starts from: the reference subject and the warm-start gait.

A robot YAML may name both (``subject:``, ``start:``); the options override them.
"""

from __future__ import annotations

import logging
from dataclasses import replace
from typing import Any

import numpy as np

from hzd_cli.errors import ConfigError
from hzd_cli.io.gait_file import GaitSpec, load_gait
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.description import RobotDescription
from hzd_cli.model.robot.kinematics import RobotKinematics

log = logging.getLogger(__name__)


def warm_start(config, system: HybridSystem) -> GaitSpec | None:
    """The gait to start from: ``--start``, else the robot's shipped one (robot YAML ``start:``)
    unless ``--from-scratch``, else None; it must hold its state on the last guard."""
    path = config.start or (None if config.from_scratch else system.robot.description.start)
    if path is None:
        return None
    warm = load_gait(path)
    if warm.initial_state is None:
        raise ConfigError("the start gait has no initial_state (its state on the last guard)", key="start", file=path)
    return warm


def with_reference_subject(config, description: RobotDescription) -> Any:
    """The options with the robot YAML's reference subject (``subject:``) where none is given."""
    if config.subject is not None or description.subject is None:
        return config
    log.warning("hzd optimize: no --subject given; using the robot YAML's reference subject %s", description.subject)
    return replace(config, subject=description.subject)


def require_outputs(system: HybridSystem, names: tuple[str, ...]) -> None:
    """ConfigError (key ``outputs``) naming the first output the robot lacks a segment or point for,
    found by evaluating each at the neutral configuration before any work."""
    robot = system.robot
    kin = RobotKinematics(robot, robot.neutral, np.zeros(robot.nv))
    for name in names:
        try:
            output(name)(kin)
        except KeyError as error:
            raise ConfigError(f"output '{name}' cannot be evaluated on robot '{robot.name}': {error.args[0]}",
                              key="outputs", file=robot.description.path,
                              hint="choose outputs built from the segments and points its robot YAML defines") from None
