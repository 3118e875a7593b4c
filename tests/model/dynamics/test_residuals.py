"""Dynamics and impact residuals: zero on the simulator's solutions, derivatives by central differences.

The plain residuals here use only the composite-base model of the Robot (pin.rnea, pin.crba),
Robot.passive_forces and contact_constraints: no derivative algorithm and not the chain-base
model of the exact derivatives.
"""

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.model.dynamics.contact_dynamics import (
    constrained_dynamics,
    contact_constraints,
)
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.dynamics.residuals import (
    constraint_jacobian_and_hessian,
    dynamics_residual,
    impact_residual,
    passive_jacobians,
)
from hzd_cli.model.robot.derivative_model import derivative_model
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.motion_kinematics import MotionKinematics
from tests.support.derivative_checks import (
    ROBOT_NAMES,
    central_difference,
    check,
    contact_sets,
    random_state,
    robot_named,
)


def actuation(robot):
    """B (nv, m) of all the robot's actuators."""
    return robot.actuation_matrix(tuple(robot.actuators))


def constraint_jacobian(robot, q, contacts):
    return contact_constraints(RobotKinematics(robot, q, np.zeros(robot.nv)), contacts)[0]


def plain_dynamics(robot, q, v, a, u, lam, contacts, B):
    """M a + h - tau_passive - B u - Jc^T lam from pin.rnea on the robot's own model."""
    passive = robot.passive_forces(q, v)
    tau = pin.rnea(robot.model, robot.model.createData(), q, v, a) - (0.0 if passive is None else passive)
    return tau - B @ u - constraint_jacobian(robot, q, contacts).T @ lam


def plain_impact(robot, q, v_minus, v_plus, impulse, contacts):
    M = pin.crba(robot.model, robot.model.createData(), q)
    M = np.triu(M) + np.triu(M, 1).T
    return M @ (v_plus - v_minus) - constraint_jacobian(robot, q, contacts).T @ impulse


@pytest.fixture(params=ROBOT_NAMES)
def name(request):
    return request.param


def test_residual_vanishes_on_the_constrained_dynamics(name):
    """An independent check: contact_dynamics solves Zhao (12)-(14) for a and lam."""
    robot = robot_named(name)
    B = actuation(robot)
    for seed, contacts in enumerate(contact_sets(name)):
        q, v, _ = random_state(robot, seed)
        u = 20.0 * np.random.default_rng(seed).standard_normal(B.shape[1]) * np.abs(B).max(axis=0)
        dyn = constrained_dynamics(RobotKinematics(robot, q, v), contacts, B)
        a, lam = dyn.acceleration(u), dyn.wrench(u)
        res = dynamics_residual(robot, q, v, a, u, lam, contacts, B)
        scale = np.linalg.norm(B @ u) + np.linalg.norm(res.dr_dlam @ lam) + np.linalg.norm(res.dr_da @ a)
        assert np.linalg.norm(res.r) < 1e-12 * scale, (contacts, np.linalg.norm(res.r), scale)
        np.testing.assert_allclose(res.r, plain_dynamics(robot, q, v, a, u, lam, contacts, B), atol=1e-11 * scale)


@pytest.mark.parametrize("seed", [0, 1])
def test_residual_derivatives_match_central_differences(name, seed):
    robot = robot_named(name)
    B = actuation(robot)
    contacts = tuple(robot.description.contacts)              # every contact type of the robot at once
    q, v, a = random_state(robot, seed)
    rng = np.random.default_rng(100 + seed)
    u = rng.standard_normal(B.shape[1])
    lam = 100.0 * rng.standard_normal(constraint_jacobian(robot, q, contacts).shape[0])
    res = dynamics_residual(robot, q, v, a, u, lam, contacts, B)
    f = lambda q_, v_, a_, u_, l_: plain_dynamics(robot, q_, v_, a_, u_, l_, contacts, B)   # noqa: E731
    np.testing.assert_allclose(res.r, f(q, v, a, u, lam), atol=1e-9)
    check(f"{name} dynamics dr/dq", res.dr_dq, central_difference(lambda x: f(x, v, a, u, lam), q))
    check(f"{name} dynamics dr/dv", res.dr_dv, central_difference(lambda x: f(q, x, a, u, lam), v))
    check(f"{name} dynamics dr/da", res.dr_da, central_difference(lambda x: f(q, v, x, u, lam), a))
    check(f"{name} dynamics dr/du", res.dr_du, central_difference(lambda x: f(q, v, a, x, lam), u))
    check(f"{name} dynamics dr/dlam", res.dr_dlam, central_difference(lambda x: f(q, v, a, u, x), lam))


def test_impact_residual_vanishes_on_the_plastic_impact(name):
    robot = robot_named(name)
    for seed, contacts in enumerate(contact_sets(name)):
        q, v_minus, _ = random_state(robot, seed)
        result = plastic_impact(robot, q, v_minus, contacts)
        res = impact_residual(robot, q, v_minus, result.v_plus, result.impulse, contacts)
        scale = np.linalg.norm(res.dr_dv_plus @ v_minus)
        assert np.linalg.norm(res.r) < 1e-12 * scale, (contacts, np.linalg.norm(res.r), scale)


@pytest.mark.parametrize("seed", [0, 1])
def test_impact_residual_derivatives_match_central_differences(name, seed):
    robot = robot_named(name)
    contacts = tuple(robot.description.contacts)
    q, v_minus, v_plus = random_state(robot, seed)
    impulse = 10.0 * np.random.default_rng(200 + seed).standard_normal(constraint_jacobian(robot, q, contacts).shape[0])
    res = impact_residual(robot, q, v_minus, v_plus, impulse, contacts)
    f = lambda q_, vm, vp, p: plain_impact(robot, q_, vm, vp, p, contacts)   # noqa: E731
    np.testing.assert_allclose(res.r, f(q, v_minus, v_plus, impulse), atol=1e-10)
    check(f"{name} impact dr/dq", res.dr_dq, central_difference(lambda x: f(x, v_minus, v_plus, impulse), q))
    check(f"{name} impact dr/dv-", res.dr_dv_minus, central_difference(lambda x: f(q, x, v_plus, impulse), v_minus))
    check(f"{name} impact dr/dv+", res.dr_dv_plus, central_difference(lambda x: f(q, v_minus, x, impulse), v_plus))
    check(f"{name} impact dr/dimpulse", res.dr_dimpulse,
          central_difference(lambda x: f(q, v_minus, v_plus, x), impulse))


def test_passive_jacobians_reproduce_the_springs_and_dampers():
    atrias = robot_named("atrias")
    P_q, P_v = passive_jacobians(atrias)
    q, v, _ = random_state(atrias, 3)
    np.testing.assert_allclose(P_q @ q + P_v @ v, atrias.passive_forces(q, v), rtol=1e-13, atol=1e-9)
    assert np.count_nonzero(P_q) == 16 and np.count_nonzero(P_v) == 16     # four springs, 2 x 2 entries each
    assert not any(m.any() for m in passive_jacobians(robot_named("amber2")))


def test_hessian_contraction_agrees_with_the_velocity_derivatives(name):
    """Two Pinocchio algorithms: sum_k lam_k dJ_k/dq (kinematic Hessians) applied to v equals
    d(Jc v)/dq^T lam (forward-kinematics derivatives), since the Hessian of a point is symmetric."""
    robot = robot_named(name)
    contacts = tuple(robot.description.contacts)
    q, v, a = random_state(robot, 5)
    terms = MotionKinematics(robot, q, v, a).contact_terms(contacts)
    lam = np.random.default_rng(6).standard_normal(terms.position.size)
    Jc, dJtlam_dq = constraint_jacobian_and_hessian(robot, derivative_model(robot), q, contacts, lam)
    np.testing.assert_allclose(Jc, terms.jacobian, atol=1e-14)
    np.testing.assert_allclose(dJtlam_dq @ v, terms.velocity_q.T @ lam, rtol=1e-12, atol=1e-12)
