"""The plastic impact (Ames (4), Zhao (18)): the new contacts stop, the ground pushes, angular
momentum about the impact point is kept, loop closures hold; on every edge with an impact the
velocity jumps by J^T Lambda, kinetic energy drops by that of the jump, and an independent KKT
solve gives Pinocchio's velocity and impulse."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import swap_role
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.kneed_biped import pinned_state
from tests.support.shipped_robots import (
    configuration_on,
    cycle,
    held_after,
    impact_cases,
    robot,
    striking_state,
    system,
    velocity_on,
)


def test_impact_stops_the_new_contact_and_pushes_up(biped):
    q, v = pinned_state(biped, {"left_thigh_pitch": -0.3, "left_knee": 0.05, "right_thigh_pitch": 0.35,
                                "right_knee": 0.05}, [-1.2, 0.1, 0.2, -1.0])
    q[1] -= biped.point_position(q, "swing_ankle")[1]     # swing foot on the ground
    result = plastic_impact(biped, q, v, ("swing_foot",))
    kin = RobotKinematics(biped, q, result.v_plus)
    x, z = kin.point("swing_ankle")
    assert abs(x.rate) < 1e-10 and abs(z.rate) < 1e-10
    assert result.normal_impulse("swing_foot") > 0


def angular_momentum_about(robot, q, v, point):
    pin.computeCentroidalMomentum(robot.model, robot.dynamics_data, q, v)
    hg = robot.dynamics_data.hg
    com = pin.centerOfMass(robot.model, robot.dynamics_data, q)
    r = com - np.array([point[0], 0.0, point[1]])
    return float(hg.angular[1] + (np.cross(r, hg.linear))[1])


def test_impact_conserves_angular_momentum_about_the_impact_point(biped):
    q, v = pinned_state(biped, {"left_thigh_pitch": -0.3, "left_knee": 0.05, "right_thigh_pitch": 0.35,
                                "right_knee": 0.05}, [-1.2, 0.1, 0.2, -1.0])
    contact = biped.point_position(q, "swing_ankle")
    before = angular_momentum_about(biped, q, v, contact)
    after = angular_momentum_about(biped, q, plastic_impact(biped, q, v, ("swing_foot",)).v_plus, contact)
    assert abs(after - before) < 1e-10 * max(1.0, abs(before))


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


# -- every edge with an impact: the kneed biped's foot strike and the shipped robots' ----------------
EDGES = [("kneed_biped", 0), *impact_cases()]


def striking(name: str, index: int):
    """The robot, a striking state (q, v-) on the edge's guard, the contacts held after the impact,
    their Jacobian (closures first) and the mass matrix at q."""
    sys_ = cycle(name)
    r = sys_.robot
    q, v = striking_state(sys_, index)
    held = held_after(sys_, index)
    J, *_ = contact_constraints(RobotKinematics(r, q, v), held)
    M = pin.crba(r.model, r.dynamics_data, q)
    return r, q, v, held, J, np.triu(M) + np.triu(M, 1).T


@pytest.mark.parametrize("name,index", EDGES)
def test_the_held_contacts_stop_and_the_velocity_jumps_by_their_impulse(name, index):
    """J v+ = 0 (every contact held after the impact, and the loop closures, at rest) and
    M (v+ - v-) = J^T Lambda with the impulse the result reports, row for row."""
    r, q, v, held, J, M = striking(name, index)
    result = plastic_impact(r, q, v, held)
    _, _, _, rows = contact_constraints(RobotKinematics(r, q, v), held)
    assert result.rows == rows and result.impulse.shape == (J.shape[0],)
    assert np.max(np.abs(J @ result.v_plus)) < 1e-10
    jump = M @ (result.v_plus - v)
    np.testing.assert_allclose(jump, J.T @ result.impulse, atol=1e-9 * max(1.0, np.max(np.abs(jump))))


@pytest.mark.parametrize("name,index", EDGES)
def test_kinetic_energy_drops_by_the_energy_of_the_velocity_jump(name, index):
    """A plastic impact loses kinetic energy: T(v-) - T(v+) = 1/2 (v+ - v-)^T M (v+ - v-) > 0, since
    the jump J^T Lambda is M-orthogonal to v+ (v+^T J^T Lambda = (J v+)^T Lambda = 0)."""
    r, q, v, held, _, M = striking(name, index)
    v_plus = plastic_impact(r, q, v, held).v_plus
    before, after = 0.5 * v @ M @ v, 0.5 * v_plus @ M @ v_plus
    jump = 0.5 * (v_plus - v) @ M @ (v_plus - v)
    assert jump > 0.0 and after < before
    assert before - after == pytest.approx(jump, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("name,index", EDGES)
def test_an_independent_kkt_solve_gives_pinocchios_velocity_and_impulse(name, index):
    """v+ is the velocity closest to v- in the kinetic-energy metric with J v = 0 (Gauss's principle
    for impulses): the KKT system [[M, -J^T], [J, 0]] [v+; Lambda] = [M v-; 0], solved by numpy's
    least squares with M from CRBA, against pinocchio.impulseDynamics."""
    r, q, v, held, J, M = striking(name, index)
    result = plastic_impact(r, q, v, held)
    k = J.shape[0]
    kkt = np.block([[M, -J.T], [J, np.zeros((k, k))]])
    solution = np.linalg.lstsq(kkt, np.concatenate([M @ v, np.zeros(k)]), rcond=None)[0]
    np.testing.assert_allclose(solution[:r.nv], result.v_plus, atol=1e-9)
    np.testing.assert_allclose(solution[r.nv:], result.impulse, atol=1e-9 * max(1.0, np.max(np.abs(result.impulse))))
