"""The SLIP-inspired optimization of ATRIAS (Zhao Appendix B): pre-impact construction (60)-(61),
named constraints SC1-SC9 and periodicity, and a short solver run (fast settings)."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.model import slip_inspired_optimization as so
from hzd_cli.model.closed_loop import ClosedLoop
from hzd_cli.model.contact_dynamics import contact_constraints
from hzd_cli.model.controller import output_state
from hzd_cli.model.hybrid_system import HybridSystem
from hzd_cli.model.robot_kinematics import RobotKinematics
from hzd_cli.model.robot_library import load_robot
from hzd_cli.model.simulator import Simulator, Tolerances
from hzd_cli.stages.slip_gait import SlipConfig, run_slip


@pytest.fixture(scope="module")
def setup():
    robot = load_robot("atrias")
    system = HybridSystem(robot, "multi_domain")
    slip = run_slip(SlipConfig(rate=50.0))
    tr = slip.trajectory
    reference = (tr.t, tr.x, tr.z)
    start = so.kinematic_start(system, (tr.t, tr.x, tr.z, tr.liftoff_time), slip.gait.step_length)
    problem = so.SlipInspiredProblem(system, reference, slip.gait.model.touchdown_angle, start[0],
                                     epsilon=100.0, mu=0.8)
    return robot, system, slip, start, problem


def test_outputs_are_motor_combinations(setup):
    robot, system, *_ = setup
    kin = RobotKinematics(robot, robot.configuration({"left_thigh_motor": 0.3, "left_shin_motor": -0.5}),
                          np.zeros(robot.nv))
    assert kin.joint_output("theta_msl").value == pytest.approx(-0.1)
    assert kin.joint_output("theta_msk").value == pytest.approx(0.8)
    assert all(d.spec.outputs == so.OUTPUTS for d in system.domains)


def test_pre_impact_point_lies_on_guard_and_surface(setup):
    robot, system, _, start, problem = setup
    beta = problem.beta(*start)
    gait, x = problem.pre_impact(beta)
    n = robot.nq
    kin = RobotKinematics(robot, x[:n], x[n:])
    assert abs(kin.point("swing_ankle")[1].value) < 1e-10                        # SC1
    _, _, pos, _ = contact_constraints(kin, ("stance_foot",))
    assert np.max(np.abs(pos[robot.closure_matrix.shape[0]:])) < 1e-10           # stance foot at the origin
    state = output_state(kin, system.gait_for(gait), so.OUTPUTS, gait.tau_offset)
    assert max(abs(y.value) for y in state.y2) < 1e-9 and max(abs(y.rate) for y in state.y2) < 1e-9
    assert np.allclose(x[:n][problem.zd_q], beta[problem.n_alpha:problem.n_alpha + 4])
    assert np.allclose(x[n:][problem.zd_v], beta[problem.n_alpha + 4:])
    q_plus, v_plus, _ = system.reset(1, x[:n], x[n:])                            # tau = 0 after the impact
    post = output_state(RobotKinematics(robot, q_plus, v_plus), gait, so.OUTPUTS, gait.tau_offset)
    assert abs(post.tau.value) < 1e-12


def test_named_constraints_and_periodicity_match_a_simulated_step(setup):
    robot, system, _, start, problem = setup
    beta = problem.beta(*start)
    ev = problem.evaluate(beta)
    assert ev.error == ""
    for name in ("SC1_guard", "SC3_y2[theta_msl]", "SC4_dy2[theta_mnsk]", "SC9_touchdown_angle",
                 "periodic_q[base_pitch]", "periodic_v[{swing}_shin]"):
        assert name in ev.eq_names
    for prefix in ("SC2", "SC5", "SC6", "SC7", "SC8"):
        assert any(n.startswith(prefix) for n in ev.ineq_names)
    assert ev.eq.shape == (len(ev.eq_names),) and ev.ineq.shape == (len(ev.ineq_names),)
    # periodicity = the state one Simulator step later, minus theta_z^-, theta_z_dot^-
    traj = Simulator(ClosedLoop(system, ev.gait, 100.0), so.TOLERANCES).run(ev.x_minus, 1, record=False,
                                                                              check=False)
    end, n = traj.step_ends[0], robot.nq
    k = ev.eq_names.index("periodic_q[base_pitch]")
    expect = np.concatenate([end[:n][problem.zd_q] - ev.x_minus[:n][problem.zd_q],
                             end[n:][problem.zd_v] - ev.x_minus[n:][problem.zd_v]])
    assert np.allclose(ev.eq[k:k + 9], expect, atol=1e-6)


def test_touchdown_angle_definition(setup):
    robot, *_ = setup
    q = so.rigid_configuration(robot, 0.0, (-0.2, 1.2), (0.25, 1.2))
    com = so.center_of_mass(robot, q)
    foot = robot.point_position(q, "swing_ankle")
    assert so.touchdown_angle(robot, q) == pytest.approx(np.arctan2(com[1] - foot[1], foot[0] - com[0]))
    assert 0.0 < so.touchdown_angle(robot, q) < np.pi / 2


def test_pre_impact_does_not_depend_on_earlier_evaluations(setup):
    robot, system, slip, start, problem = setup
    beta = problem.beta(*start)
    other = beta.copy()
    other[problem.n_alpha:problem.n_alpha + 4] += (0.005, -0.005, 0.005, 0.005)   # theta_z^- elsewhere
    _, x_after_other = (problem.pre_impact(other), problem.pre_impact(beta))[1]
    fresh = so.SlipInspiredProblem(system, (problem.t_ref, problem.x_ref, problem.z_ref), problem.touchdown,
                                   start[0], epsilon=100.0, mu=0.8)
    _, x_fresh = fresh.pre_impact(beta)
    assert np.allclose(x_after_other, x_fresh, atol=1e-10)


def test_single_support_runs_to_the_strike_when_the_foot_dips_at_lift_off(setup):
    """At the kinematic start the trailing foot leaves with a tangential force (SC7 at lift-off
    violated) and dips below the ground before it rises; the problem's single support arms the
    strike guard only above CLEARANCE, so the step runs on to the strike and the dip shows in
    the early SC8 margins."""
    robot, system, _, start, problem = setup
    ev = problem.evaluate(problem.beta(*start))
    double, single = ev.segments
    assert single.t[0] == double.t[-1] and np.allclose(single.x[0], double.x[-1])
    assert single.t[-1] - single.t[0] > 0.1
    n = robot.nq
    heights = np.array([robot.point_position(x[:n], "swing_ankle")[1] for x in single.x])
    assert heights.min() < 0.0 and abs(heights[-1]) < 1e-9 and heights.max() > so.CLEARANCE
    eq, ineq = dict(zip(ev.eq_names, ev.eq)), dict(zip(ev.ineq_names, ev.ineq))
    assert abs(eq["SC7_liftoff_tangential_force"]) > 0.1
    assert min(v for k, v in ineq.items() if k.startswith("SC8_swing_foot_height_early")) < 0.0


class _Circle:
    """x0^2 + x1^2 = 1, x0 = x1, x2 >= 0.5 (a stand-in for the problem's interface)."""

    class _Ev:
        gait = object()

    def equalities(self, x):
        return np.array([x[0] ** 2 + x[1] ** 2 - 1.0, x[0] - x[1]])

    def inequalities(self, x):
        return np.array([x[2] - 0.5])

    def evaluate(self, x):
        return self._Ev()


def test_curvature_scales_measure_where_the_linearization_holds():
    fun = lambda x: np.array([x[0], x[1] + 100.0 * x[1] ** 2])           # noqa: E731
    x = np.zeros(2)
    J, scales = so.curvature_scales(fun, x, fun(x), np.ones(2))
    assert np.allclose(J, np.eye(2), atol=1e-4)
    assert scales[0] == pytest.approx(1.0)                    # linear: clipped to its base scale
    assert scales[1] == pytest.approx(1.0 / 200.0, rel=2e-3)  # |J| / |f''| (forward differences)


def test_broyden_feasibility_restoration_meets_the_constraints():
    problem = _Circle()
    res = so.restore_feasibility_broyden(problem, np.array([2.0, 0.3, 0.0]), tol=1e-10, margin=1e-3)
    assert res.feasible
    assert np.allclose(res.x[:2], np.sqrt(0.5), atol=1e-9) and res.x[2] >= 0.5
    assert res.jacobians >= 1 and res.evaluations >= 3 * 2 + 1


@pytest.fixture(scope="module")
def short_run(setup):
    """optimize_slip_inspired with no time for phase one beyond its first Jacobian (fast settings)."""
    _, system, slip, start, problem = setup
    ev0 = problem.evaluate(problem.beta(*start))
    tr = slip.trajectory
    res = so.optimize_slip_inspired(system, (tr.t, tr.x, tr.z), slip.gait.model.touchdown_angle, start,
                                    feasibility_seconds=0.0, tolerances=Tolerances(1e-6, 1e-6, 1.5))
    return ev0, res


def test_short_run_returns_a_named_result(short_run):
    ev0, res = short_run
    assert set(ev0.eq_names) == set(res.equalities) and set(ev0.ineq_names) == set(res.inequalities)
    assert {"t", "com_x_robot", "com_z_robot", "com_x_slip", "com_z_slip"} <= set(res.curves)
    assert res.gait.tau_offset is not None and res.x_minus.shape == (38,)
    assert res.evaluations >= 2 * 38  # the curvature scales: two evaluations per parameter
    assert not res.success and "NOT feasible" in res.message
