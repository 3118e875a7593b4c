"""The shipped robots AMBER2, ATRIAS and Bolt: realistic states and a finite-difference check.

States are realistic: configurations are projected onto the stance contacts (and the loop
closures) from each robot's guard seed, velocities lie in the null space of the active
constraints, like :func:`tests.support.kneed_biped.pinned_state`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.linalg import null_space

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import Domain, HybridSystem, swap_role
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot

#: Shipped robot -> (domain cycle, documented total mass [kg] from its README.md).
ROBOTS = {"amber2": ("multi_domain", 70.0), "atrias": ("multi_domain", 58.1876), "bolt": ("under", 1.25387789)}
#: The domain each robot's passive energy test holds (its stance contacts).
ENERGY_DOMAIN = {"amber2": "intermediate", "atrias": "single_support", "bolt": "single_support"}


@lru_cache(maxsize=None)
def robot(name: str) -> Robot:
    return load_robot(name)


def system(name: str) -> HybridSystem:
    return HybridSystem(robot(name), ROBOTS[name][0])


@lru_cache(maxsize=None)
def kneed_biped() -> Robot:
    """The kneed biped of Ames 2011 (subject 1, Winter's mass placement), as the ``biped`` fixture."""
    return load_robot("kneed_biped", published_parameters("ames_s1", "winter"))


def cycle(name: str, variant: str | None = None) -> HybridSystem:
    """A domain cycle of any robot: the kneed biped's (``full`` unless told), or a shipped robot's."""
    if name == "kneed_biped":
        return HybridSystem(kneed_biped(), variant or "full")
    return HybridSystem(robot(name), variant or ROBOTS[name][0])


def domain(name: str, domain_name: str) -> Domain:
    return next(d for d in system(name).domains if d.name == domain_name)


def held_rows(r: Robot, contacts: tuple[str, ...], touching: tuple[str, ...]) -> tuple[list[int], np.ndarray]:
    """Rows of contact_constraints(contacts + touching) to drive to target, and the targets.

    Closures keep their value at zero, every contact point is put on the ground (z = 0) and
    the first contact also at x = 0.
    """
    kin = RobotKinematics(r, r.neutral, np.zeros(r.nv))
    _, _, _, rows = contact_constraints(kin, contacts + touching)
    n_closures = r.closure_matrix.shape[0]
    keep = list(range(n_closures))
    for i, role in enumerate(contacts + touching):
        for j, component in enumerate(CONTACT_TYPES[r.description.contacts[role].type]):
            if component == "z" or (i == 0 and component == "x"):
                keep.append(rows[role].start + j)
    return keep, np.zeros(len(keep))


def configuration_on(r: Robot, contacts: tuple[str, ...], touching: tuple[str, ...] = ()) -> np.ndarray:
    """The guard seed projected by Gauss-Newton onto closures, contacts and touching points."""
    q = r.configuration(r.description.guard_seed)
    keep, target = held_rows(r, contacts, touching)
    for _ in range(50):
        J, _, pos, _ = contact_constraints(RobotKinematics(r, q, np.zeros(r.nv)), contacts + touching)
        residual = pos[keep] - target
        if np.max(np.abs(residual)) < 1e-13:
            return q
        q = q - np.linalg.lstsq(J[keep], residual, rcond=None)[0]
    raise AssertionError(f"{r.name}: no configuration on {contacts + touching}")


def velocity_on(r: Robot, q: np.ndarray, contacts: tuple[str, ...], seed: int = 0, scale: float = 0.5
                ) -> np.ndarray:
    """A velocity that keeps the closures and the contacts (null space of their Jacobian) [rad/s, m/s]."""
    J, *_ = contact_constraints(RobotKinematics(r, q, np.zeros(r.nv)), contacts)
    basis = null_space(J)
    w = np.random.default_rng(seed).normal(size=basis.shape[1])
    return scale * basis @ (w / np.linalg.norm(w))


def state_on(name: str, domain_name: str, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A state (q, v) in a domain: its contacts on the ground and held."""
    r, d = robot(name), domain(name, domain_name)
    q = configuration_on(r, d.contacts)
    return q, velocity_on(r, q, d.contacts, seed)


def total_energy(r: Robot, q: np.ndarray, v: np.ndarray) -> float:
    """Kinetic + potential + spring energy [J]."""
    return r.mechanical_energy(q, v) + r.spring_energy(q)


def striking_state(sys_: HybridSystem, index: int, seed: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """A state on the guard of domain ``index`` of any robot's cycle: its contacts held, the points of
    the leaving edge's impact on the ground, the first of them striking at 0.5 m/s downwards."""
    r, d = sys_.robot, sys_.domains[index]
    striking = tuple(r.description.contacts[c].point for c in d.spec.impact)
    q = configuration_on(r, d.contacts, tuple(d.spec.impact))
    v = velocity_on(r, q, d.contacts, seed=seed)
    return q, v * (-0.5 / RobotKinematics(r, q, v).point(striking[0])[1].rate)


def held_after(sys_: HybridSystem, index: int) -> tuple[str, ...]:
    """The contacts that hold after the impact leaving domain ``index``, named before the relabelling
    (docs/robots.md): the next domain's contacts (swapped back where the edge relabels), then the
    reset's ``holds``."""
    spec, nxt = sys_.domains[index].spec, sys_.domains[sys_.next_index(index)]
    held = tuple(swap_role(c) if spec.relabel else c for c in nxt.contacts)
    return held + tuple(c for c in spec.holds if c not in held)


def impact_cases() -> list[tuple[str, int]]:
    """(robot, index of the domain whose outgoing edge has an impact)."""
    return [(name, i) for name in sorted(ROBOTS) for i, d in enumerate(system(name).domains) if d.spec.impact]


def finite_difference_check(r: Robot, f, jet_of, h: float = 1e-6) -> None:
    """A jet's Jacobian and drift against central differences of its value f(q)."""
    rng = np.random.default_rng(8)
    q0 = r.configuration(r.description.guard_seed) + rng.uniform(-0.1, 0.1, r.nq)
    v0, a0 = rng.normal(size=r.nv), rng.normal(size=r.nv)
    jet = jet_of(RobotKinematics(r, q0, v0))
    fd = np.array([(f(q0 + h * e) - f(q0 - h * e)) / (2 * h) for e in np.eye(r.nq)])
    np.testing.assert_allclose(jet.J, fd, atol=1e-7)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (f(path(hh)) - 2 * f(path(0.0)) + f(path(-hh))) / hh**2
    assert jet.J @ a0 + jet.drift == pytest.approx(accel, abs=1e-5)
