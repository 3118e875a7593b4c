"""Physical invariants of the robot model: energy, impacts, relabelling, Jacobians."""

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.contact_dynamics import (
    constrained_dynamics,
    contact_constraints,
)
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.outputs.definitions import OUTPUTS
from hzd_cli.model.robot.kinematics import RobotKinematics


@pytest.fixture(scope="module")
def biped():
    return load_robot("kneed_biped", published_parameters("ames_s1", "winter"))


def pinned_state(robot, joints, rates):
    """A state with the stance foot at the origin and at rest (base from the joint angles)."""
    q = robot.configuration(joints)
    q[:2] -= robot.point_position(q, "stance_ankle")
    v = np.zeros(robot.nv)
    v[2:] = rates
    J, *_ = contact_constraints(RobotKinematics(robot, q, v), ("stance_foot",))
    v[:2] = -np.linalg.solve(J[:, :2], J[:, 2:] @ v[2:])
    return q, v


JOINTS = {"left_thigh_pitch": 0.25, "left_knee": 0.3, "right_thigh_pitch": -0.4, "right_knee": 0.6}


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


def test_relabelling_twice_is_the_identity_and_swaps_the_legs(biped):
    R = biped.relabel
    np.testing.assert_array_equal(R @ R, np.eye(biped.nq))
    rng = np.random.default_rng(1)
    q = rng.uniform(-0.5, 0.5, biped.nq)
    kin, kin_r = RobotKinematics(biped, q, np.zeros(6)), RobotKinematics(biped, R @ q, np.zeros(6))
    assert kin_r.pitch("stance_thigh").value == pytest.approx(kin.pitch("swing_thigh").value, abs=1e-14)
    assert kin_r.pitch("swing_shank").value == pytest.approx(kin.pitch("stance_shank").value, abs=1e-14)


def test_relabelling_matrix_in_ames_coordinates_is_equation_8(biped):
    """theta(R q) = R_8 theta(q) with theta = (theta_sf, theta_sk, theta_hip, theta_nsk)."""
    R8 = np.array([[1, 1, -1, -1], [0, 0, 0, 1], [0, 0, -1, 0], [0, 1, 0, 0]], dtype=float)
    names = ("theta_sf", "theta_sk", "theta_hip", "theta_nsk")
    rng = np.random.default_rng(2)
    for _ in range(3):
        q = rng.uniform(-0.6, 0.6, biped.nq)
        theta = np.array([OUTPUTS[n](RobotKinematics(biped, q, np.zeros(6))).value for n in names])
        theta_r = np.array([OUTPUTS[n](RobotKinematics(biped, biped.relabel @ q, np.zeros(6))).value for n in names])
        np.testing.assert_allclose(theta_r, R8 @ theta, atol=1e-13)


def test_a_guard_state_maps_into_the_next_domain(biped):
    system = HybridSystem(biped, "full")
    q, v = pinned_state(biped, {"left_thigh_pitch": -0.3, "right_thigh_pitch": 0.3}, [-1.2, 0.1, 0.2, -1.0])
    assert biped.point_position(q, "swing_ankle")[1] == pytest.approx(0.0, abs=1e-15)  # both feet down
    qp, vp, impact = system.reset(0, q, v)
    kin = RobotKinematics(biped, qp, vp)
    x, z = kin.point("stance_ankle")                      # the old swing foot, now stance
    assert abs(z.value) < 1e-12 and abs(x.rate) < 1e-10 and abs(z.rate) < 1e-10
    assert kin.point("swing_ankle")[1].value == pytest.approx(0.0, abs=1e-12)
    assert kin.point("swing_ankle")[1].rate > 0          # the trailing foot lifts off


#: Outputs the point-foot biped can evaluate (the others need feet or a torso).
BIPED_OUTPUTS = sorted(n for n in OUTPUTS if n not in ("theta_nsf", "theta_sa", "theta_tor"))


@pytest.mark.parametrize("name", BIPED_OUTPUTS)
def test_output_jacobians_and_drifts_match_finite_differences(biped, name):
    rng = np.random.default_rng(7)
    q0, v0, a0 = rng.uniform(-0.5, 0.5, 6), rng.normal(size=6), rng.normal(size=6)
    q0[1] = 0.9
    f = lambda q: OUTPUTS[name](RobotKinematics(biped, q, np.zeros(6))).value  # noqa: E731
    jet = OUTPUTS[name](RobotKinematics(biped, q0, v0))
    h = 1e-6
    fd = np.array([(f(q0 + h * e) - f(q0 - h * e)) / (2 * h) for e in np.eye(6)])
    np.testing.assert_allclose(jet.J, fd, atol=1e-7)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (f(path(hh)) - 2 * f(path(0.0)) + f(path(-hh))) / hh**2
    assert jet.J @ a0 + jet.drift == pytest.approx(accel, abs=1e-5)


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


def test_actuation_types_by_zhao_counting(biped):
    assert HybridSystem(biped, "full").domains[0].actuation == "full"
    assert HybridSystem(biped, "under").domains[0].actuation == "under"


def test_center_of_mass_jet_matches_finite_differences(biped):
    rng = np.random.default_rng(9)
    q0, v0, a0 = rng.uniform(-0.5, 0.5, 6), rng.normal(size=6), rng.normal(size=6)
    com = lambda q: np.array([c.value for c in RobotKinematics(biped, q, np.zeros(6)).center_of_mass()])  # noqa
    jets = RobotKinematics(biped, q0, v0).center_of_mass()
    J = np.stack([j.J for j in jets])
    h = 1e-6
    np.testing.assert_allclose(J, np.stack([(com(q0 + h * e) - com(q0 - h * e)) / (2 * h) for e in np.eye(6)], 1),
                               atol=1e-8)
    hh = 1e-4
    path = lambda t: q0 + v0 * t + 0.5 * a0 * t * t  # noqa: E731
    accel = (com(path(hh)) - 2 * com(path(0.0)) + com(path(-hh))) / hh**2
    np.testing.assert_allclose(J @ a0 + np.array([j.drift for j in jets]), accel, atol=1e-5)
