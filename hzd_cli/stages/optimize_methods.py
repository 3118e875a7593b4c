"""The gait problems ``hzd optimize`` can pose, by name: one registry instead of a chain of cases.

Each method turns the options, the robot and its domain cycle into a solved, written gait
(an ``optimize`` artifact that simulate, stability and export-trajectory read). A method
says which cycles it applies to; a robot's default is the first in :data:`METHODS` whose
reference and cycle it fits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Protocol

from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem


class OptimizeOutcome(Protocol):
    """What every method returns: a written gait with its report."""

    def summary(self) -> dict[str, Any]:
        """The ``--json`` summary."""

    def report(self) -> str:
        """The printed report."""


@dataclass(frozen=True)
class GaitMethod:
    """A gait problem and its solver.

    Attributes:
        name: The ``--method`` value.
        description: One line for the help and the errors.
        module, function: Where its stage function lives (imported when it runs: start-up time).
        applies: The system -> None if the method can pose its problem, else why not.
    """

    name: str
    description: str
    module: str
    function: str
    applies: Callable[[HybridSystem], str | None]

    def run(self, config, choice: RobotChoice, system: HybridSystem) -> OptimizeOutcome:
        from importlib import import_module

        return getattr(import_module(self.module), self.function)(config, choice, system)


def _single_domain(system: HybridSystem) -> str | None:
    if system.robot.description.reference != "human":
        return f"its reference is '{system.robot.description.reference}', not human data"
    return None if len(system) == 1 else f"the cycle '{system.variant}' has {len(system)} domains, not one"


def _slip(system: HybridSystem) -> str | None:
    return None if system.robot.description.reference == "slip" else "the robot YAML's reference is not 'slip'"


def _human_reference(system: HybridSystem) -> str | None:
    return None if system.robot.description.reference == "human" else \
        f"its reference is '{system.robot.description.reference}'; collocation fits human data"


#: The methods, in the order in which a robot's default is chosen.
METHODS: dict[str, GaitMethod] = {m.name: m for m in (
    GaitMethod("theorem1", "Ames 2011 Theorem 1 on a single domain (closed-form PHZD constraints)",
               "hzd_cli.stages.optimize_theorem1", "run_theorem1", _single_domain),
    GaitMethod("slip", "Zhao's SLIP-inspired optimization (63) over simulated steps (ATRIAS)",
               "hzd_cli.stages.optimize_slip_inspired", "run_slip_inspired", _slip),
    GaitMethod("collocation", "direct collocation of any cycle: one sparse NLP with exact derivatives, by IPOPT",
               "hzd_cli.stages.optimize_collocation", "run_collocation", _human_reference),
)}


def method_for(name: str | None, system: HybridSystem) -> GaitMethod:
    """The named method, or the robot's default; ValueError naming why a method does not apply."""
    if name is None:
        return next(m for m in METHODS.values() if m.applies(system) is None)
    method = METHODS[name]
    reason = method.applies(system)
    if reason is not None:
        raise ValueError(f"method '{name}' ({method.description}) does not apply to robot "
                         f"'{system.robot.name}': {reason}")
    return method
