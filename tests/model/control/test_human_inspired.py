"""The human-inspired controller drives the outputs to zero at rate eps (Ames (17)); a singular
decoupling matrix is named by its domain."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hzd_cli.errors import SingularDecouplingError
from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.model.control.human_inspired import solve_decoupled
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.paths import REPO

GAIT = REPO / "configs" / "ames2011_table2_s1_gait.yaml"


@pytest.fixture(scope="module")
def loop():
    return closed_loop_of(load_gait(GAIT))


def perturbed_post_impact(loop, dq):
    """The PHZD point's post-impact state with the joints moved and the contact held."""
    x = start_state(load_gait(GAIT), loop)
    n = loop.n
    q, v, _ = loop.system.reset(0, x[:n], x[n:])
    q = q.copy()
    q[2:] += dq
    kin = RobotKinematics(loop.robot, q, v)
    J, _, pos, _ = contact_constraints(kin, loop.system.domains[0].contacts)
    q[:2] -= pos                                         # stance contact back at the origin
    J, *_ = contact_constraints(RobotKinematics(loop.robot, q, v), loop.system.domains[0].contacts)
    v = v - np.linalg.lstsq(J, J @ v, rcond=None)[0]
    return np.concatenate([q, v])


def test_outputs_follow_the_linear_error_dynamics(loop):
    """y2(t) = (y0 + (ydot0 + eps y0) t) exp(-eps t) and y1(t) = y1(0) exp(-2 eps t) exactly."""
    x0 = perturbed_post_impact(loop, np.array([0.02, -0.03, 0.04, 0.05]))
    tau0 = loop.tau_start(x0)
    eps = loop.epsilon
    ev0 = loop.evaluate(0, x0, tau0, None)
    y0 = np.array([y.value for y in ev0.outputs.y2])
    yd0 = np.array([y.rate for y in ev0.outputs.y2])
    assert np.max(np.abs(y0)) > 1e-3                   # really perturbed
    sol = solve_ivp(lambda t, x: loop.evaluate(0, x, tau0, None).xdot, (0, 0.15), x0, method="DOP853",
                    rtol=1e-11, atol=1e-11, t_eval=[0.05, 0.1, 0.15])
    for t, x in zip(sol.t, sol.y.T):
        ev = loop.evaluate(0, x, tau0, None)
        y = np.array([yy.value for yy in ev.outputs.y2])
        np.testing.assert_allclose(y, (y0 + (yd0 + eps * y0) * t) * np.exp(-eps * t), atol=1e-7)
        assert ev.outputs.y1 == pytest.approx(ev0.outputs.y1 * np.exp(-2 * eps * t), abs=1e-7)


def test_singular_decoupling_matrix_is_named():
    with pytest.raises(SingularDecouplingError, match="single_support"):
        solve_decoupled(np.array([[1.0, 2.0], [2.0, 4.0]]), np.ones(2), "single_support", check=True)
    with pytest.raises(SingularDecouplingError, match="outputs but only"):
        solve_decoupled(np.ones((3, 2)), np.ones(3), "d")
