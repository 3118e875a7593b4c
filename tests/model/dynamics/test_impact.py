"""The plastic impact (Ames (4), Zhao (18)): the new contacts stop, the ground pushes, angular
momentum about the impact point is kept, loop closures hold."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import swap_role
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.kneed_biped import pinned_state
from tests.support.shipped_robots import configuration_on, impact_cases, robot, system, velocity_on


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
