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


def warm_start(config, system: HybridSystem, shipped: bool = True) -> GaitSpec | None:
    """The gait to start from: ``--start``, else (if ``shipped``) the robot's shipped one (robot YAML
    ``start:``) unless ``--from-scratch``, else None; it must hold its state on the last guard."""
    path = config.start or (None if config.from_scratch or not shipped else system.robot.description.start)
    return None if path is None else _gait_on_guard(path, "start", "the start gait")


def shipped_design(config, system: HybridSystem) -> GaitSpec | None:
    """The robot YAML's ``design:`` (a collocation design of its reference subject), the collocation
    method's start unless ``--start`` or ``--from-scratch`` is given; it must hold its state on the last
    guard."""
    path = system.robot.description.design
    if path is None or config.start is not None or config.from_scratch:
        return None
    return _gait_on_guard(path, "design", "the robot's design")


def _gait_on_guard(path, key: str, what: str) -> GaitSpec:
    """The gait at ``path``, which must hold its state on the last guard (ConfigError naming ``key``)."""
    gait = load_gait(path)
    if gait.initial_state is None:
        raise ConfigError(f"{what} has no initial_state (its state on the last guard)", key=key, file=path)
    return gait


def with_reference_subject(config, description: RobotDescription) -> Any:
    """The options with the robot YAML's reference subject (``subject:``) where none is given."""
    if config.subject is not None or description.subject is None:
        return config
    log.warning("hzd optimize: no --subject given; using the robot YAML's reference subject %s", description.subject)
    return replace(config, subject=description.subject)


def require_outputs(system: HybridSystem, names: tuple[str, ...]) -> None:
    """ConfigError (key ``outputs``) before any work unless a single-domain cycle can use the outputs
    (the velocity-modulating one first): each can be evaluated on the robot (found at the neutral
    configuration), and the controlled ones (all but the first where the ankle is unactuated) are
    as many as the domain's actuators, since the decoupling matrix of Ames (17) is square only then
    (one short leaves a degree of freedom, e.g. Bolt's torso, outside the zero dynamics)."""
    robot, domain = system.robot, system.domains[0]
    kin = RobotKinematics(robot, robot.neutral, np.zeros(robot.nv))
    for name in names:
        try:
            output(name)(kin)
        except KeyError as error:
            raise ConfigError(f"output '{name}' cannot be evaluated on robot '{robot.name}': {error.args[0]}",
                              key="outputs", file=robot.description.path,
                              hint="choose outputs built from the segments and points its robot YAML defines") from None
    controlled = names[1:] if domain.actuation == "under" else names
    if len(controlled) != len(domain.actuators):
        raise ConfigError(f"{len(controlled)} controlled outputs ({', '.join(controlled)}) for the "
                          f"{len(domain.actuators)} actuators of '{robot.name}' in '{domain.name}': the controller "
                          "(Ames (17)) needs one output per actuator", key="outputs",
                          hint="outputs of the human data describe only the legs; a robot with a torso actuated "
                               "at the hips needs a torso output too")
