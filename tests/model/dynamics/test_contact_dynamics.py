"""Constrained dynamics with holonomic contacts: passive motion conserves energy with the contacts
held, contact Jacobians and drifts, forces at rest, every shipped domain solvable."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from hzd_cli.model.dynamics.contact_dynamics import (
    constrained_dynamics,
    contact_constraints,
)
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.kneed_biped import JOINTS, pinned_state
from tests.support.shipped_robots import (
    ENERGY_DOMAIN,
    ROBOTS,
    configuration_on,
    domain,
    robot,
    state_on,
    system,
    total_energy,
    velocity_on,
)


def test_passive_pinned_motion_conserves_energy(biped):
    q0, v0 = pinned_state(biped, JOINTS, [0.5, -1.0, 2.0, 0.3])
    B = np.zeros((biped.nv, 0))

    def rhs(_, x):
        q, v = x[:biped.nq], x[biped.nq:]
        dyn = constrained_dynamics(RobotKinematics(biped, q, v), ("stance_foot",), B)
        return np.concatenate([v, dyn.a0])

    sol = solve_ivp(rhs, (0.0, 2.0), np.concatenate([q0, v0]), method="DOP853", rtol=1e-12, atol=1e-12,
                    dense_output=False, t_eval=np.linspace(0, 2, 41))
    energies = [biped.mechanical_energy(x[:6], x[6:]) for x in sol.y.T]
    e0 = energies[0]
    assert max(abs(e - e0) for e in energies) / abs(e0) < 1e-8
    foot = biped.point_position(sol.y[:6, -1], "stance_ankle")
    assert np.linalg.norm(foot) < 1e-8


def test_contact_jacobian_and_drift_match_finite_differences(biped):
    rng = np.random.default_rng(8)
    q0, v0, a0 = rng.uniform(-0.5, 0.5, 6), rng.normal(size=6), rng.normal(size=6)
    pos = lambda q: biped.point_position(q, "swing_ankle")  # noqa: E731
    J, drift, _, _ = contact_constraints(RobotKinematics(biped, q0, v0), ("swing_foot",))
    h = 1e-6
    fd = np.stack([(pos(q0 + h * e) - pos(q0 - h * e)) / (2 * h) for e in np.eye(6)], axis=1)
    np.testing.assert_allclose(J, fd, atol=1e-8)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (pos(path(hh)) - 2 * pos(path(0.0)) + pos(path(-hh))) / hh**2
    np.testing.assert_allclose(J @ a0 + drift, accel, atol=1e-5)


def test_contact_force_balances_gravity_at_rest(biped):
    """At rest with the joints' gravity torques applied, nothing accelerates and the ground carries the weight."""
    q, v = pinned_state(biped, JOINTS, [0, 0, 0, 0])
    domain = HybridSystem(biped, "full").domains[0]
    kin = RobotKinematics(biped, q, v)
    dyn = constrained_dynamics(kin, domain.contacts, domain.B)
    g = pin.computeGeneralizedGravity(biped.model, biped.dynamics_data, q)
    J = contact_constraints(kin, domain.contacts)[0]
    u_and_force = np.linalg.solve(np.hstack([domain.B, J.T]), g)   # B u + J^T F = G
    u = u_and_force[:4]
    assert np.max(np.abs(dyn.acceleration(u))) < 1e-9
    np.testing.assert_allclose(dyn.wrench(u), u_and_force[4:], atol=1e-9)
    assert dyn.wrench(u)[1] == pytest.approx(biped.total_mass * 9.81, rel=1e-12)


def test_amber2_flat_foot_is_rank_three_with_the_vertical_toe_contact():
    r = robot("amber2")
    kin = RobotKinematics(r, configuration_on(r, ("stance_heel", "stance_toe_vertical")), np.zeros(r.nv))
    J_vertical = contact_constraints(kin, ("stance_heel", "stance_toe_vertical"))[0]
    J_point = contact_constraints(kin, ("stance_heel", "stance_toe"))[0]
    assert J_vertical.shape[0] == 3 and np.linalg.matrix_rank(J_vertical) == 3
    assert J_point.shape[0] == 4 and np.linalg.matrix_rank(J_point) == 3     # redundant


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
