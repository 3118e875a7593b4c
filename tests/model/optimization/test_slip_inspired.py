"""The SLIP-inspired optimization of ATRIAS (Zhao Appendix B): pre-impact construction (60)-(61),
named constraints SC1-SC9 and periodicity, and a short solver run (fast settings)."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.errors import SimulationError
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization import slip_inspired as so
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.stages.slip_gait import SlipConfig, slip_result


@pytest.fixture(scope="session")   # session: the slow test using it runs first, the others later (tests/conftest.py)
def setup():
    robot = load_robot("atrias")
    system = HybridSystem(robot, "multi_domain")
    slip = slip_result(SlipConfig(rate=50.0))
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


def test_named_constraints_and_periodicity_match_simulated_steps(setup):
    robot, system, _, start, problem = setup
    beta = problem.beta(*start)
    ev = problem.evaluate(beta)
    assert ev.error == ""
    for name in ("SC1_guard", "SC3_y2[theta_msl]", "SC4_dy2[theta_mnsk]", "SC9_touchdown_angle",
                 "periodic_q[base_pitch][step 1]", f"periodic_v[{{swing}}_shin][step {so.STEPS}]"):
        assert name in ev.eq_names
    for prefix in ("SC2", "SC5", "SC6", "SC7", "SC8"):
        assert any(n.startswith(prefix) for n in ev.ineq_names)
    assert ev.eq.shape == (len(ev.eq_names),) and ev.ineq.shape == (len(ev.ineq_names),)
    # periodicity: z_k - z_{k-1} over the Simulator's steps from x^-, z_0 = (theta_z^-, theta_z_dot^-)
    traj = Simulator(ClosedLoop(system, ev.gait, 100.0), so.TOLERANCES).run(ev.x_minus, so.STEPS, record=False,
                                                                              check=False)
    n = robot.nq
    z = [np.concatenate([x[:n][problem.zd_q], x[n:][problem.zd_v]]) for x in [ev.x_minus, *traj.step_ends]]
    weight = np.concatenate([np.ones(4), np.full(5, so.RATE_WEIGHT)])
    k = ev.eq_names.index("periodic_q[base_pitch][step 1]")
    expect = np.concatenate([(b - a) * weight for a, b in zip(z, z[1:])])
    assert np.allclose(ev.eq[k:k + 9 * so.STEPS], expect, atol=1e-6)


def test_zhaos_constraint_set_has_no_periodicity_rows(setup):
    """steps = 0 is (63) as Zhao poses it: SC1-SC9 only, the same rows otherwise."""
    _, system, _, start, problem = setup
    zhao = so.SlipInspiredProblem(system, (problem.t_ref, problem.x_ref, problem.z_ref), problem.touchdown,
                                  start[0], epsilon=100.0, mu=0.8, steps=0)
    beta = problem.beta(*start)
    full, bare = problem.evaluate(beta), zhao.evaluate(beta)
    assert not any(n.startswith("periodic") for n in bare.eq_names)
    keep = [i for i, n in enumerate(full.eq_names) if not n.startswith("periodic")]
    assert np.allclose(bare.eq, full.eq[keep]) and np.allclose(bare.ineq, full.ineq)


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


def test_simulated_lift_off_does_not_depend_on_the_rounding_of_the_foot_height(setup):
    """At the kinematic start the trailing foot is driven into the ground at lift-off, where its
    height is the held contact's rounding: the Simulator arms the strike guard once the foot
    has risen (Tolerances.clearance), so single support runs on to the strike whatever that
    rounding's sign, and a checked run reports the foot going into the ground."""
    robot, system, _, start, problem = setup
    ev = problem.evaluate(problem.beta(*start))
    double, _ = ev.segments
    sim = Simulator(ClosedLoop(system, ev.gait, 100.0), Tolerances(1e-9, 1e-9, 1.5))
    n, x = robot.nq, double.x[-1]
    J = RobotKinematics(robot, x[:n], x[n:]).point("swing_ankle")[1].J
    ends = []
    for shift in (-1e-12, 0.0, 1e-12):
        seg = sim.flow(1, x + np.concatenate([shift * J / (J @ J), np.zeros(n)]), double.t[-1],
                       ev.gait.tau_offset, 0, record=False)
        assert seg.below_ground is not None
        ends.append(seg.t[-1])
    assert ends[0] - double.t[-1] > 0.1 and np.ptp(ends) < 1e-8
    with pytest.raises(SimulationError, match="into the ground") as error:
        sim.run(ev.x_minus, 1, record=False, check=True)
    assert error.value.reason == "foot_below_ground"


@pytest.fixture(scope="module")
def short_run(setup):
    """optimize_slip_inspired with one evaluation per phase (the start's, so no difference Jacobian,
    whose columns are the run's cost: each a simulated step): not solved, but every constraint is
    named in the result. The phases' Levenberg-Marquardt steps are tested in test_feasibility.py."""
    _, system, slip, start, problem = setup
    ev0 = problem.evaluate(problem.beta(*start))
    tr = slip.trajectory
    res = so.optimize_slip_inspired(system, (tr.t, tr.x, tr.z), slip.gait.model.touchdown_angle, start,
                                    restore_evaluations=1, steps=1,
                                    tolerances=Tolerances(1e-6, 1e-6, 1.5, so.CLEARANCE))
    return ev0, res


def test_short_run_returns_a_named_result(short_run):
    ev0, res = short_run
    one_step = {n for n in ev0.eq_names if "[step" not in n or n.endswith("[step 1]")}     # the run's steps=1
    assert one_step == set(res.equalities) and set(ev0.ineq_names) == set(res.inequalities)
    assert {"t", "com_x_robot", "com_z_robot", "com_x_slip", "com_z_slip"} <= set(res.curves)
    assert res.gait.tau_offset is not None and res.x_minus.shape == (38,)
    assert res.iterations == 0 and res.evaluations >= 2
    assert not res.success
    assert res.message == "SC1-SC9: evaluation limit reached; periodic over 1 step: evaluation limit reached"


def test_cost_residuals_are_the_cost_59_and_their_jacobian_its_derivative(setup):
    """|r|^2 = COST_SCALE Cost_SLIP (59); dr/dbeta against central differences, zero beyond alpha and the pitch."""
    _, _, _, start, problem = setup
    beta = problem.beta(*start)
    r = problem.cost_residuals(beta)
    assert r @ r == pytest.approx(so.COST_SCALE * problem.slip_cost(beta), rel=1e-12)
    J = problem.cost_residual_jacobian(beta)
    for j in (0, 3, problem.n_alpha - 1, problem.n_alpha):
        e = np.zeros(beta.size)
        e[j] = 1e-6
        central = (problem.cost_residuals(beta + e) - problem.cost_residuals(beta - e)) / 2e-6
        assert np.allclose(J[:, j], central, rtol=1e-4, atol=1e-6)
    assert not J[:, problem.n_alpha + 1:].any()
