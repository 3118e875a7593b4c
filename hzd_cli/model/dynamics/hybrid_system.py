"""The hybrid system of a gait: a directed cycle of domains, Zhao (2)-(18).

Each domain v has holonomic contacts (the constraints of (12)-(13)), actuators (B_v),
an actuation type by Zhao's counting (m_v against n - n_c), a guard (a unilateral
constraint h_v reaching zero while decreasing, (17)) and the reset map of the edge
leaving it, (18): identity, or plastic impact (:mod:`hzd_cli.model.dynamics.impact`) followed by
relabelling q -> R q, v -> R v when stance and swing legs trade roles. The kneed biped
is a cycle of one domain (Ames (2)-(8)); AMBER2 has three, ATRIAS two.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import RobotModelError
from hzd_cli.model.dynamics.contact_dynamics import AffineDynamics, normal_index
from hzd_cli.model.dynamics.impact import ImpactResult, plastic_impact
from hzd_cli.model.robot.description import CONTACT_TYPES, DomainSpec
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot


def swap_role(role: str) -> str:
    """The role's name after relabelling: stance_* <-> swing_*."""
    if role.startswith("stance_"):
        return "swing_" + role[len("stance_"):]
    if role.startswith("swing_"):
        return "stance_" + role[len("swing_"):]
    return role


@dataclass(frozen=True)
class Domain:
    """One resolved domain of the cycle.

    Attributes:
        spec: Its YAML declaration.
        B: Actuation matrix (nv, m).
        limits: Torque bounds of its actuators [N m], (m,).
        n_constraints: Number of holonomic constraints n_c (loop closures and contacts).
        actuation: ``full``, ``under`` or ``over`` (Zhao Sect. III-B: m = / < / > n - n_c).
    """

    spec: DomainSpec
    B: np.ndarray
    limits: np.ndarray
    n_constraints: int
    actuation: str

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def contacts(self) -> tuple[str, ...]:
        return self.spec.contacts

    @property
    def actuators(self) -> tuple[str, ...]:
        return self.spec.actuators

    def guard(self, kin: RobotKinematics, dyn: AffineDynamics | None, u: np.ndarray | None) -> float:
        """h_v: height of the guard's point [m], or normal force of its contact [N]."""
        kind, target = self.spec.guard
        if kind == "height":
            return kin.point(target)[1].value
        rows = dyn.contact_rows[target]
        return float(dyn.wrench(u)[rows][normal_index(kin.robot, target)])


class HybridSystem:
    """The domain cycle of one robot variant (a key of the YAML's ``hybrid``).

    Attributes:
        robot: The robot.
        variant: Name of the cycle (``full``, ``under``, ...).
        domains: The domains in cycle order; the edge leaving domain i enters i + 1 mod N.
    """

    def __init__(self, robot: Robot, variant: str) -> None:
        desc = robot.description
        if variant not in desc.hybrid:
            raise RobotModelError(f"robot has no domain cycle '{variant}'; cycles: {', '.join(desc.hybrid)}",
                                  file=desc.path, name="hybrid")
        self.robot = robot
        self.variant = variant
        self.domains = [self._domain(spec) for spec in desc.hybrid[variant]]
        self._check_edges()

    def _domain(self, spec: DomainSpec) -> Domain:
        n_c = self.robot.closure_matrix.shape[0]
        n_c += sum(len(CONTACT_TYPES[self.robot.description.contacts[c].type]) for c in spec.contacts)
        m = len(spec.actuators)
        free = self.robot.nv - n_c
        actuation = "full" if m == free else ("under" if m < free else "over")
        return Domain(spec, self.robot.actuation_matrix(spec.actuators), self.robot.torque_limits(spec.actuators),
                      n_c, actuation)

    def _check_edges(self) -> None:
        for i, domain in enumerate(self.domains):
            target = self.domains[(i + 1) % len(self.domains)]
            arriving = {swap_role(c) if domain.spec.relabel else c for c in domain.spec.impact}
            missing = arriving - set(target.contacts)
            if missing:
                raise RobotModelError(f"the impact leaving domain '{domain.name}' establishes contact "
                                      f"'{sorted(missing)[0]}', which the next domain '{target.name}' does not hold",
                                      file=self.robot.description.path, name=f"hybrid.{self.variant}")

    def gait_for(self, gait):
        """The gait with the per-domain outputs the domains declare (``outputs:`` in the YAML)."""
        if all(d.spec.outputs is None for d in self.domains):
            return gait
        subsets = [d.spec.outputs if d.spec.outputs is not None else gait.outputs for d in self.domains]
        for domain, names in zip(self.domains, subsets):
            missing = [n for n in names if n not in gait.outputs]
            if missing:
                raise RobotModelError(f"domain '{domain.name}' controls output '{missing[0]}', which the gait does "
                                      f"not define", file=self.robot.description.path,
                                      name=f"hybrid.{self.variant}.{domain.name}.outputs")
        return gait.with_domain_outputs(subsets)

    def __len__(self) -> int:
        return len(self.domains)

    def next_index(self, i: int) -> int:
        return (i + 1) % len(self.domains)

    def reset(self, i: int, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, ImpactResult | None]:
        """Zhao (18) on the edge leaving domain i: (q+, v+) and the impact (None if smooth)."""
        spec = self.domains[i].spec
        impact = None
        if spec.impact:
            nxt = self.domains[self.next_index(i)]
            held = tuple(swap_role(c) if spec.relabel else c for c in nxt.contacts)
            held += tuple(c for c in spec.holds if c not in held)
            impact = plastic_impact(self.robot, q, v, held)
            v = impact.v_plus
        if spec.relabel:
            R = self.robot.relabel
            q, v = R @ q, R @ v
        return q, v, impact
