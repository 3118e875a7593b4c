"""The shipped robots AMBER2, ATRIAS and Bolt: model, physics, impacts, relabelling, domains.

States are realistic: configurations are projected onto the stance contacts (and the loop
closures) from each robot's guard seed, velocities lie in the null space of the active
constraints, like ``pinned_state`` in test_robot_physics.py.
"""

from __future__ import annotations

import importlib.util
import sys
from functools import lru_cache

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import null_space

from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot
from hzd_cli.model.dynamics.contact_dynamics import (
    constrained_dynamics,
    contact_constraints,
)
from hzd_cli.model.dynamics.hybrid_system import Domain, HybridSystem, swap_role
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.outputs.definitions import OUTPUTS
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


# -- the model -----------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_robot_loads_with_its_documented_mass(name):
    r = robot(name)
    assert r.total_mass == pytest.approx(ROBOTS[name][1], rel=1e-9)
    assert (ROBOTS_DIR / name / "README.md").is_file()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(-0.8, 0.8, r.nq)
        M = pin.crba(r.model, r.dynamics_data, q)
        M = np.triu(M) + np.triu(M, 1).T
        assert np.min(np.linalg.eigvalsh(M)) > 0
        assert M[0, 0] == pytest.approx(r.total_mass) and M[1, 1] == pytest.approx(r.total_mass)


def test_degrees_of_freedom_by_zhao_counting():
    """n = coordinates - loop closures: AMBER2 3 + 6, ATRIAS 3 + 4 + 4 (Zhao Ex. 6), Bolt 3 + 4."""
    assert {n: robot(n).nv - robot(n).closure_matrix.shape[0] for n in ROBOTS} == {"amber2": 9, "atrias": 11, "bolt": 7}


def test_actuation_types_by_zhao_counting():
    assert [d.actuation for d in system("amber2").domains] == ["over", "full", "under"]
    assert [d.actuation for d in system("atrias").domains] == ["under", "under"]
    assert [d.actuation for d in system("bolt").domains] == ["under"]


@pytest.mark.parametrize("name", ["amber2", "atrias"])
def test_committed_urdf_is_the_generators_output(name):
    path = ROBOTS_DIR / name / "make_urdf.py"
    spec = importlib.util.spec_from_file_location(f"{name}_make_urdf", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    assert getattr(module, f"{name}_urdf")() == (ROBOTS_DIR / name / f"{name}.urdf").read_text()


def test_amber2_segments_follow_winters_fractions():
    r = robot("amber2")
    masses = {r.model.names[j]: r.model.inertias[j].mass for j in range(1, r.model.njoints)}
    assert masses["left_hip"] == pytest.approx(0.100 * 70.0) and masses["right_knee"] == pytest.approx(0.0465 * 70.0)
    assert masses["left_ankle"] == pytest.approx(0.0145 * 70.0)
    assert r.lengths["thigh"] == pytest.approx((0.530 - 0.285) * 1.70)
    assert r.lengths["shank"] == pytest.approx((0.285 - 0.039) * 1.70)
    hip = r.point_position(r.neutral, "hip") - r.point_position(r.neutral, "stance_heel")
    assert hip[1] == pytest.approx(0.530 * 1.70)                 # the hip stands at 0.530 H


def test_amber2_flat_foot_is_rank_three_with_the_vertical_toe_contact():
    r = robot("amber2")
    kin = RobotKinematics(r, configuration_on(r, ("stance_heel", "stance_toe_vertical")), np.zeros(r.nv))
    J_vertical = contact_constraints(kin, ("stance_heel", "stance_toe_vertical"))[0]
    J_point = contact_constraints(kin, ("stance_heel", "stance_toe"))[0]
    assert J_vertical.shape[0] == 3 and np.linalg.matrix_rank(J_vertical) == 3
    assert J_point.shape[0] == 4 and np.linalg.matrix_rank(J_point) == 3     # redundant


def test_atrias_motor_sees_the_reflected_rotor_inertia():
    """Along the gear closure (rotor = 50 motor) the motor coordinate carries J_gear + 50^2 J_rotor."""
    r = robot("atrias")
    M = pin.crba(r.model, r.dynamics_data, r.neutral)
    M = np.triu(M) + np.triu(M, 1).T
    e = np.zeros(r.nv)
    e[r.coordinate_index("left_thigh_motor")], e[r.coordinate_index("left_thigh_rotor")] = 1.0, 50.0
    assert e @ M @ e == pytest.approx(2.85377e-3 + 2500 * 1.5e-3)
    assert np.allclose(r.closure_matrix @ e, 0.0)


def test_atrias_parallelogram_closes_where_the_closures_hold():
    r = robot("atrias")
    q = configuration_on(r, ("stance_foot",))
    pin.framesForwardKinematics(r.model, r.data, q)
    for side in ("left", "right"):
        a = r.data.oMf[r.model.getFrameId(f"{side}_lower_leg_pin")].translation
        b = r.data.oMf[r.model.getFrameId(f"{side}_four_bar_pin")].translation
        np.testing.assert_allclose(a, b, atol=1e-12)


def test_pitches_are_counter_clockwise_positive():
    """Segment pitches from the points against the joint coordinates and their URDF axes."""
    rng = np.random.default_rng(5)
    for name, thigh, shank in (("amber2", (1, "left_hip"), (1, "left_hip", -1, "left_knee")),
                               ("atrias", (1, "left_thigh"), (1, "left_thigh", 1, "left_lower_leg")),
                               ("bolt", (-1, "FL_HFE"), (-1, "FL_HFE", -1, "FL_KFE"))):
        r = robot(name)
        q = rng.uniform(-0.4, 0.4, r.nq)
        kin = RobotKinematics(r, q, np.zeros(r.nv))

        def expected(terms):
            return q[2] + sum(s * q[r.coordinate_index(j)] for s, j in zip(terms[::2], terms[1::2]))
        assert kin.pitch("stance_thigh").value == pytest.approx(expected(thigh), abs=1e-12)
        assert kin.pitch("stance_shank").value == pytest.approx(expected(shank), abs=1e-12)
        if "torso" in r.description.segments:
            assert kin.pitch("torso").value == pytest.approx(q[2], abs=1e-12)


# -- physics -------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_passive_motion_with_the_stance_contacts_held_conserves_energy(name):
    """Kinetic + potential + spring energy + the energy the springs' dampers dissipated (integrated
    alongside) stays constant; ATRIAS's dampers do dissipate over the second."""
    r, d = robot(name), domain(name, ENERGY_DOMAIN[name])
    q0, v0 = state_on(name, d.name, seed=1)
    B = np.zeros((r.nv, 0))

    def rhs(_, x):
        q, v = x[:r.nq], x[r.nq:-1]
        a = constrained_dynamics(RobotKinematics(r, q, v), d.contacts, B).a0
        return np.concatenate([v, a, [r.spring_dissipation(v)]])

    sol = solve_ivp(rhs, (0.0, 1.0), np.concatenate([q0, v0, [0.0]]), method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=np.linspace(0.0, 1.0, 21))
    assert sol.success
    energies = np.array([total_energy(r, x[:r.nq], x[r.nq:-1]) + x[-1] for x in sol.y.T])
    assert np.max(np.abs(energies - energies[0])) / abs(energies[0]) < 1e-8
    if name == "atrias":
        assert sol.y[-1, -1] > 1e-6 * abs(energies[0])
    _, _, pos0, _ = contact_constraints(RobotKinematics(r, q0, v0), d.contacts)
    _, _, pos1, _ = contact_constraints(RobotKinematics(r, sol.y[:r.nq, -1], sol.y[r.nq:-1, -1]), d.contacts)
    np.testing.assert_allclose(pos1, pos0, atol=1e-8)        # contacts and closures held


def impact_cases() -> list[tuple[str, int]]:
    """(robot, index of the domain whose outgoing edge has an impact)."""
    return [(name, i) for name in sorted(ROBOTS) for i, d in enumerate(system(name).domains) if d.spec.impact]


@pytest.mark.parametrize("name,index", impact_cases())
def test_impact_stops_the_new_contacts_and_pushes_up(name, index):
    r, sys_ = robot(name), system(name)
    d = sys_.domains[index]
    striking = tuple(r.description.contacts[c].point for c in d.spec.impact)
    q = configuration_on(r, d.contacts, tuple(d.spec.impact))
    v = velocity_on(r, q, d.contacts, seed=2)
    v = v * (-0.5 / RobotKinematics(r, q, v).point(striking[0])[1].rate)   # striking at 0.5 m/s downwards
    q_plus, v_plus, impact = sys_.reset(index, q, v)
    nxt = sys_.domains[sys_.next_index(index)]
    J, *_ = contact_constraints(RobotKinematics(r, q_plus, v_plus), nxt.contacts)
    assert np.max(np.abs(J @ v_plus)) < 1e-10               # new contacts at rest, closures kept
    for role in d.spec.impact:
        held = swap_role(role) if d.spec.relabel else role
        assert held in nxt.contacts
        assert impact.normal_impulse(role) > 0


def test_atrias_impact_keeps_the_closures():
    r, sys_ = robot("atrias"), system("atrias")
    q = configuration_on(r, ("stance_foot",), ("swing_foot",))
    v = velocity_on(r, q, ("stance_foot",), seed=4)
    impact = plastic_impact(r, q, v, ("swing_foot", "stance_foot"))
    assert np.max(np.abs(r.closure_matrix @ impact.v_plus)) < 1e-10
    assert np.max(np.abs(r.closure_matrix @ sys_.reset(1, q, v)[1])) < 1e-10


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_relabelling_twice_is_the_identity_and_swaps_the_legs(name):
    r = robot(name)
    R = r.relabel
    np.testing.assert_array_equal(R @ R, np.eye(r.nq))
    q = np.random.default_rng(6).uniform(-0.5, 0.5, r.nq)
    kin, kin_r = RobotKinematics(r, q, np.zeros(r.nv)), RobotKinematics(r, R @ q, np.zeros(r.nv))
    pairs = [s for s in {**r.description.segments, **r.description.feet} if s.startswith("stance_")]
    assert pairs
    for stance in pairs:
        swing = swap_role(stance)
        assert kin_r.pitch(stance).value == pytest.approx(kin.pitch(swing).value, abs=1e-13)
        assert kin_r.pitch(swing).value == pytest.approx(kin.pitch(stance).value, abs=1e-13)
    q_closed = configuration_on(r, system(name).domains[-1].contacts)
    np.testing.assert_allclose(r.closure_matrix @ (R @ q_closed), 0.0, atol=1e-12)  # closures kept


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_each_domain_has_solvable_constrained_dynamics(name):
    r = robot(name)
    rng = np.random.default_rng(7)
    for d in system(name).domains:
        q = configuration_on(r, d.contacts)
        v = velocity_on(r, q, d.contacts, seed=3)
        kin = RobotKinematics(r, q, v)
        dyn = constrained_dynamics(kin, d.contacts, d.B)
        u = rng.normal(size=len(d.actuators)) * 0.1 * d.limits
        J, drift, _, rows = contact_constraints(kin, d.contacts)
        accel = dyn.acceleration(u)
        assert np.all(np.isfinite(accel)) and set(rows) == set(d.contacts)
        assert np.max(np.abs(J @ accel + drift)) < 1e-8 * max(1.0, np.max(np.abs(accel)))
        assert np.isfinite(d.guard(kin, dyn, u))


# -- Jacobians -----------------------------------------------------------------------------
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


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_point_jacobians_match_finite_differences(name):
    r = robot(name)
    for role in r.point_frames:
        for axis in (0, 1):
            finite_difference_check(r, lambda q: r.point_position(q, role)[axis],
                                    lambda kin: kin.point(role)[axis])


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_output_jacobians_match_finite_differences(name):
    r = robot(name)
    zero = np.zeros(r.nv)
    segments = set(r.description.segments) | set(r.description.feet)
    needs = {"theta_nsf": {"swing_foot"}, "theta_sa": {"stance_foot"}, "theta_tor": {"torso"}}
    usable = [o for o in OUTPUTS if needs.get(o, set()) <= segments]
    for output in usable:
        finite_difference_check(r, lambda q: OUTPUTS[output](RobotKinematics(r, q, zero)).value,
                                lambda kin: OUTPUTS[output](kin))
