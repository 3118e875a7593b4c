"""What the transcription needs to know of each domain and of the edge that leaves it.

Derived from the hybrid system (Zhao (2)-(18)) and the gait's outputs, so that any cycle a
robot YAML declares is transcribed the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.dynamics.hybrid_system import Domain, HybridSystem, swap_role
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.description import CONTACT_TYPES


@dataclass(frozen=True)
class DomainPlan:
    """One domain of the cycle and the edge leaving it.

    Attributes:
        index: Position in the cycle.
        domain: The resolved domain (contacts, B, limits, actuation).
        outputs: Its position outputs (the rows of H_v, Zhao (30)).
        uses_y1: Whether the velocity output's rate is controlled (full and over actuation, Zhao (32)).
        constraint_rows: Rows of the stacked constraint forces: loop closures, then contacts.
        normal_rows: Contact role -> index of its normal force among ``constraint_rows``.
        tangential_rows: Contact role -> index of its x force (point and flat contacts).
        held_after: Contacts the impact on the leaving edge holds (its target's contacts,
            relabelled back, plus the ``holds``), or () for a smooth edge.
        new_outputs: Outputs of this domain that the domain before it does not control.
        swing_points: Points of swing contacts not held in this domain (clearance, RC9-10).
    """

    index: int
    domain: Domain
    outputs: tuple[str, ...]
    uses_y1: bool
    constraint_rows: int
    normal_rows: dict[str, int]
    tangential_rows: dict[str, int]
    held_after: tuple[str, ...]
    new_outputs: tuple[str, ...]
    swing_points: tuple[str, ...]

    @property
    def name(self) -> str:
        return self.domain.name

    @property
    def rows(self) -> int:
        """Controlled rows: y1 (if used) then the position outputs."""
        return int(self.uses_y1) + len(self.outputs)

    @property
    def over_actuated(self) -> bool:
        """More inputs than degrees of freedom (Zhao Sect. III-B): the input is the least-norm one."""
        return self.domain.actuation == "over"

    @property
    def impact(self) -> bool:
        return bool(self.domain.spec.impact)

    @property
    def relabels(self) -> bool:
        return self.domain.spec.relabel


def domain_plans(system: HybridSystem, gait: Gait) -> list[DomainPlan]:
    """The plans of every domain of the cycle, in cycle order."""
    robot, desc = system.robot, system.robot.description
    closures = robot.closure_matrix.shape[0]
    plans = []
    for i, domain in enumerate(system.domains):
        before = system.domains[(i - 1) % len(system)]
        outputs = gait.outputs_of(i)
        normal, tangential, start = {}, {}, closures
        for role in domain.contacts:
            components = CONTACT_TYPES[desc.contacts[role].type]
            normal[role] = start + components.index("z")
            if "x" in components:
                tangential[role] = start + components.index("x")
            start += len(components)
        held = ()
        if domain.spec.impact:
            target = system.domains[system.next_index(i)]
            held = tuple(swap_role(c) if domain.spec.relabel else c for c in target.contacts)
            held += tuple(c for c in domain.spec.holds if c not in held)
        entering_major = before.spec.relabel
        new = outputs if entering_major else tuple(o for o in outputs if o not in gait.outputs_of((i - 1) % len(system)))
        held_points = {desc.contacts[c].point for c in domain.contacts}
        swing = tuple(dict.fromkeys(desc.contacts[c].point for c in desc.contacts
                                    if c.startswith("swing_") and desc.contacts[c].point not in held_points))
        plans.append(DomainPlan(i, domain, outputs, domain.actuation in ("full", "over"), start, normal,
                                tangential, held, new, swing))
    return plans


def closing_continuity(nv: int, base_x: int) -> np.ndarray:
    """Indices of q that the edge closing the cycle carries over: all but the base's x (the step
    moves the robot forward; its periodicity is modulo that translation)."""
    return np.array([k for k in range(nv) if k != base_x])
