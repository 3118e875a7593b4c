"""Stage ``optimize-phzd``: the gait closest to a reference that meets the hybrid zero dynamics conditions.

Resolves the robot and its domain cycle, the options the robot YAML sets for it (``optimize:``
method, outputs, intervals, where no flag gives them), the reference subject (the robot YAML's
``subject:`` where ``--subject`` is not given) and the method (``--method``, else the robot's
default, in :mod:`hzd_cli.stages.optimize_methods`), then runs it: Ames Theorem 1 on a single
domain, Zhao's SLIP-inspired problem (63) for a SLIP reference, or direct collocation of any cycle.
Each writes an ``optimize`` artifact.
"""

from __future__ import annotations

from dataclasses import replace

from hzd_cli.errors import ConfigError
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.robot.description import RobotDescription
from hzd_cli.stages.optimize_config import OptimizeConfig
from hzd_cli.stages.optimize_inputs import with_reference_subject
from hzd_cli.stages.optimize_methods import METHODS, OptimizeOutcome, method_for

__all__ = ["OptimizeConfig", "run_optimize"]

#: Options that only the collocation method reads: given to another method, they would be ignored.
COLLOCATION_ONLY = ("intervals", "strike_speed", "max_eigenvalue")


def run_optimize(config: OptimizeConfig) -> OptimizeOutcome:
    """The ``optimize-phzd`` stage (module docstring)."""
    choice = RobotChoice.resolve(config.robot, config.subject, config.params, config.placement)
    robot = choice.build()
    cycles = list(robot.description.hybrid)
    system = HybridSystem(robot, cycles[0] if config.actuation not in cycles and len(cycles) == 1 else config.actuation)
    given = [k for k in COLLOCATION_ONLY if getattr(config, k) is not None]
    config = with_robot_options(replace(config, actuation=system.variant), robot.description)
    try:
        method = method_for(config.method, system)
    except ValueError as error:
        raise ConfigError(str(error), key="method",
                          hint="methods: " + "; ".join(f"{m.name}: {m.description}" for m in METHODS.values())) from None
    if given and method.name != "collocation":
        raise ConfigError(f"applies to the collocation method only, and robot '{robot.name}' is optimized by "
                          f"'{method.name}' here", key=given[0], hint="add --method collocation")
    if robot.description.reference == "human":
        config = with_reference_subject(config, robot.description)
        if config.subject is None:
            raise ConfigError("is required: the gait is fitted to a subject's human data and the robot YAML names "
                              "no reference subject ('subject:')", key="subject",
                              hint="pass --subject data/subject_mean.csv")
    return method.run(config, choice, system)


def with_robot_options(config: OptimizeConfig, description: RobotDescription) -> OptimizeConfig:
    """The options with the robot YAML's ``optimize:`` entries where no flag or config gives them."""
    given = {k: v for k, v in description.optimize.items() if getattr(config, k) is None}
    if "method" in given and given["method"] not in METHODS:
        raise ConfigError(f"unknown method '{given['method']}'", file=description.path, key="optimize.method",
                          hint="methods: " + ", ".join(METHODS))
    return replace(config, **given)
