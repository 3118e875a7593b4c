"""Multi-domain gaits: per-domain outputs, robot-declared outputs, points on PZ_v (Zhao (43)),
and the HIO constructions of Zhao Appendix A on AMBER2 (RC1-RC11), checked independently."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml
from click.testing import CliRunner
from scipy.integrate import solve_ivp

from hzd_cli.cli.main import hzd
from hzd_cli.errors import RobotModelError, SingularDecouplingError
from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot, urdf_text_of
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.human_inspired import FD_STEP, HIOProblem, HIOSettings
from hzd_cli.model.optimization.multi_domain import DifferenceJacobians
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.pivot_zero_dynamics import PivotZeroDynamics
from hzd_cli.model.zero_dynamics.surface_point import (
    SurfaceConditions,
    SurfacePoints,
    velocity_output_value,
)
from hzd_cli.stages.optimize_multi_domain import human_start
from hzd_cli.stages.stability import StabilityConfig, run_stability

SUBJECT = Path("data/subject1.csv")


@lru_cache(maxsize=None)
def amber2() -> HybridSystem:
    return HybridSystem(load_robot("amber2"), "multi_domain")


SHIPPED_GAIT = ROBOTS_DIR / "amber2" / "gait_subject_mean.yaml"
MEAN = Path("data/subject_mean.csv")
#: AMBER2's outputs (Zhao Ex. 9), the velocity output first.
NAMES = ("p_hip_lin", "theta_sa", "theta_sk", "theta_tor", "theta_nsf", "theta_nsk", "theta_hip")


@lru_cache(maxsize=None)
def shipped_problem() -> tuple[HIOProblem, np.ndarray]:
    """The HIO problem of the mean subject (eps = 10) and beta of the shipped solution."""
    return new_shipped_problem()


def new_shipped_problem(subject: Path = MEAN) -> tuple[HIOProblem, np.ndarray]:
    """As :func:`shipped_problem`, a new instance (no evaluations cached), for ``subject``'s data."""
    data = read_subject_csv(subject)
    gait, _, _ = human_start(amber2(), data, NAMES)
    problem = HIOProblem(amber2(), HumanOutputs.of_subject(data, NAMES), gait, HIOSettings(epsilon=10.0))
    spec = load_gait(SHIPPED_GAIT)
    return problem, problem.start_from_gait(spec.gait, spec.initial_state)


@lru_cache(maxsize=None)
def start():
    subject = read_subject_csv(SUBJECT)
    gait, p0, shares = human_start(amber2(), subject, NAMES)
    return subject, gait, p0, shares, HumanOutputs.of_subject(subject, NAMES)


def test_domains_take_their_outputs_from_the_yaml():
    _, gait, _, _, _ = start()
    subsets = [gait.outputs_of(i) for i in range(3)]
    assert subsets[0] == ("theta_sa", "theta_sk", "theta_tor", "theta_nsf")
    assert set(subsets[1]) == {"theta_sk", "theta_nsk", "theta_hip", "theta_tor", "theta_nsf"}
    assert len(subsets[2]) == 6
    # y1 + 4 outputs for the 9 - 4 degrees of freedom of v+, y1 + 5 for the 6 of v^i, one per motor in v-
    for domain, names in zip(amber2().domains, subsets):
        free = amber2().robot.nv - domain.n_constraints
        expected = len(domain.actuators) if domain.actuation == "under" else free - 1
        assert len(names) == expected


def test_a_domain_output_the_gait_lacks_names_the_cycle():
    _, gait, _, _, _ = start()
    partial = gait.__class__(gait.velocity_output, gait.v_hip, gait.outputs[:2], dict(gait.functions),
                             {n: gait.params[n] for n in gait.outputs[:2]})
    with pytest.raises(RobotModelError, match="domain 'post_impact' controls output 'theta_tor'"):
        amber2().gait_for(partial)


def _declared_robot(tmp_path: Path, outputs: dict) -> Robot:
    raw = yaml.safe_load((ROBOTS_DIR / "amber2" / "robot.yaml").read_text())
    raw["outputs"] = outputs
    raw["urdf"] = {"file": str(ROBOTS_DIR / "amber2" / "amber2.urdf")}
    raw.pop("start")                  # its gait lies beside the shipped YAML only
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    desc = load_robot_description(path)
    return Robot(desc, urdf_text_of(desc, None))


def test_robot_declared_linear_output_is_c_q(tmp_path: Path):
    robot = _declared_robot(tmp_path, {"leg_sum": {"{stance}_hip": 0.5, "{stance}_knee": 0.5}})
    rng = np.random.default_rng(3)
    q, v = rng.normal(size=robot.nq) * 0.3, rng.normal(size=robot.nv)
    jet = output("leg_sum")(RobotKinematics(robot, q, v))
    i, k = robot.coordinate_index("left_hip"), robot.coordinate_index("left_knee")
    assert jet.value == pytest.approx(0.5 * (q[i] + q[k]))
    assert jet.rate == pytest.approx(0.5 * (v[i] + v[k]))
    assert jet.drift == 0.0 and np.count_nonzero(jet.J) == 2


def test_declared_output_may_not_shadow_a_builtin(tmp_path: Path):
    with pytest.raises(RobotModelError, match="built-in output") as error:
        _declared_robot(tmp_path, {"theta_sk": {"{stance}_knee": 1.0}})
    assert error.value.name == "outputs.theta_sk" and str(error.value.file).endswith("robot.yaml")
    with pytest.raises(RobotModelError, match="no_such_joint") as error:
        _declared_robot(tmp_path, {"odd": {"no_such_joint": 1.0}})
    assert error.value.name == "outputs.odd"


def test_the_toe_strike_holds_the_trailing_toe_and_releases_it_at_rest():
    """``reset: {holds: [swing_toe]}``: the minor impact holds the trailing toe with the stance foot;
    afterwards it is at rest, both stance-foot points too, and its impulse is one of the impact's."""
    system, robot = amber2(), amber2().robot
    n = robot.nq
    _, gait, p0, shares, data = start()
    points = SurfacePoints(system)
    cond = SurfaceConditions(hip=p0 + gait.v_hip * shares[1] * data.duration, speed=gait.v_hip,
                             contact_x=(("swing_toe", -0.35),))
    x = points.point(0, gait, p0, cond, points.seed("stance_heel"))
    q, v, impact = system.reset(0, x[:n], x[n:])
    assert set(impact.rows) == {"stance_heel", "stance_toe_vertical", "swing_toe"}
    kin = RobotKinematics(robot, q, v)
    for point in ("swing_toe", "stance_heel", "stance_toe"):
        assert abs(kin.point(point)[1].rate) < 1e-10
    assert abs(kin.point("swing_toe")[0].rate) < 1e-10


def test_a_reset_that_holds_a_contact_not_in_its_domain_is_refused(tmp_path: Path):
    raw = yaml.safe_load((ROBOTS_DIR / "amber2" / "robot.yaml").read_text())
    raw["urdf"] = {"file": str(ROBOTS_DIR / "amber2" / "amber2.urdf")}
    raw.pop("start")
    raw["hybrid"]["multi_domain"][1]["reset"] = {"impact": [], "holds": ["swing_toe"]}
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(RobotModelError, match="holds 'swing_toe'") as error:
        load_robot_description(path)
    assert str(error.value.file).endswith("robot.yaml") and error.value.name == "hybrid.multi_domain[1]"


def test_point_on_the_intermediate_surface_meets_its_equations():
    _, gait, p0, shares, data = start()
    points = SurfacePoints(amber2())
    hip = p0 + gait.v_hip * shares[0] * data.duration
    x = points.point(1, gait, p0, SurfaceConditions(hip=hip, speed=gait.v_hip), points.seed("stance_heel"))
    robot = amber2().robot
    n = robot.nq
    kin = RobotKinematics(robot, x[:n], x[n:])
    J, _, pos, _ = contact_constraints(kin, amber2().domains[1].contacts)
    assert np.max(np.abs(pos)) < 1e-10                   # heel at the origin, toe on the ground
    assert np.max(np.abs(J @ x[n:])) < 1e-10              # contacts at rest
    state = output_state(kin, gait, gait.outputs_of(1), p0)
    assert max(abs(y.value) for y in state.y2) < 1e-10    # y2 = 0 (Zhao (43), Psi)
    assert max(abs(y.rate) for y in state.y2) < 1e-10     # d y2 = 0 (Phi)
    assert state.velocity.value == pytest.approx(hip, abs=1e-10)
    assert state.velocity.rate == pytest.approx(gait.v_hip, abs=1e-10)


def test_point_with_too_few_conditions_names_the_domain():
    _, gait, p0, _, _ = start()
    points = SurfacePoints(amber2())
    with pytest.raises(SingularDecouplingError, match="post_impact"):
        points.point(0, gait, p0, SurfaceConditions(speed=gait.v_hip), points.seed("stance_heel"))


def _flow_to_hip(loop: ClosedLoop, i: int, x0: np.ndarray, p0: float, hip_end: float) -> np.ndarray:
    """Integrate domain i of the closed loop (DOP853, 1e-11) until y_sa reaches hip_end."""
    robot, n = loop.robot, loop.robot.nq

    def event(_t, x):
        return velocity_output_value(robot, loop.gait, x[:n]) - hip_end

    event.terminal = True
    sol = solve_ivp(lambda _t, x: loop.evaluate(i, x, p0, None).xdot, (0.0, 2.0), x0, method="DOP853",
                    rtol=1e-11, atol=1e-11, events=event)
    return sol.y_events[0][0]


def test_output_transient_is_the_state_the_closed_loop_reaches():
    """From an entry off PZ (y1, y2 and dy2 all nonzero) the intermediate domain's closed loop,
    integrated, reaches at a hip position the state that OutputTransient's closed form and the
    surface point with those outputs give."""
    from hzd_cli.model.control.output_transient import OutputTransient
    _, gait, p0, shares, data = start()
    system, n = amber2(), amber2().robot.nq
    points = SurfacePoints(system)
    hip0 = p0 + gait.v_hip * shares[1] * data.duration
    x0 = points.point(1, gait, p0, SurfaceConditions(hip=hip0, speed=gait.v_hip - 0.08, y2=(0.01, -0.02, 0.0, 0.005,
                                                                                              0.0),
                                                     dy2=(0.05, 0.0, -0.1, 0.0, 0.08)), points.seed("stance_heel"))
    loop = ClosedLoop(system, gait, 10.0)
    entry = loop.evaluate(1, x0, p0, None).outputs
    controller = loop.controllers[1]
    transient = OutputTransient(hip0, entry.velocity.rate - gait.v_hip, np.array([y.value for y in entry.y2]),
                                np.array([y.rate for y in entry.y2]), gait.v_hip, controller.y1_gain,
                                controller.epsilon)
    assert transient.y1 == pytest.approx(-0.08, abs=1e-9)
    hip_end = hip0 + 0.06
    simulated = _flow_to_hip(loop, 1, x0, p0, hip_end)
    t = transient.time_at_hip(hip_end, "intermediate")
    y2, dy2 = transient.outputs_at(t)
    built = points.point(1, gait, p0, SurfaceConditions(hip=hip_end, speed=transient.speed_at(t), y2=tuple(y2),
                                                        dy2=tuple(dy2)), x0[:n])
    assert np.max(np.abs(built - simulated)) < 1e-7


def test_pivot_zero_dynamics_quadrature_equals_the_simulated_domain():
    """v- in closed form (angular momentum about the toe, a quadrature in tau) against the ODE."""
    _, gait, p0, shares, data = start()
    system = amber2()
    n = system.robot.nq
    points = SurfacePoints(system)
    hip0 = p0 + gait.v_hip * shares[0] * data.duration
    x_start = points.point(2, gait, p0, SurfaceConditions(hip=hip0, speed=gait.v_hip), points.seed("stance_toe"))
    hip_end = p0 + gait.v_hip * 0.45
    sweep = PivotZeroDynamics(system, 2).sweep(gait, p0, x_start[:n], 1.0, hip_end, np.linspace(0.0, 1.0, 5))
    simulated = _flow_to_hip(ClosedLoop(system, gait, 20.0), 2, x_start, p0, hip_end)
    assert np.max(np.abs(simulated[:n] - sweep.x_end[:n])) < 1e-9
    assert np.max(np.abs(simulated[n:] - sweep.x_end[n:])) < 1e-8
    assert 0.0 < sweep.zeta_min <= sweep.zeta_start


def test_hio_constraints_agree_with_an_independent_evaluation():
    """The HIO chain from x^- (the shipped solution's) against an independent integration of the closed
    loop: the heel strike, RC2/RC3 after it, v+ integrated to alpha_phip^v+ (the closed-form transient's
    end of v+), the toe strike and v^i integrated to alpha_phip^vi (its end, RC1 there), v- integrated
    to the heel strike (the periodicity residual)."""
    problem, x0 = shipped_problem()
    p0 = float(x0[problem.n_alpha])
    ev = problem.evaluate(x0)
    assert ev is not None
    names = " ".join(list(ev.equalities) + list(ev.inequalities))
    for tag in ("RC1", "RC2", "RC3", "RC4", "RC5", "RC6", "RC7", "RC8", "RC9-10", "RC11"):
        assert f"({tag})" in names
    g = problem.gait(x0)
    system, robot = amber2(), amber2().robot
    n, k = robot.nq, problem.n_alpha
    x_minus = problem.state_minus(x0[k + 3:])
    kin = RobotKinematics(robot, x_minus[:n], x_minus[n:])
    assert np.allclose([kin.point("stance_toe")[1].value, kin.point("stance_toe")[1].rate,
                        kin.point("stance_toe")[0].rate], 0.0, atol=1e-12)
    assert ev.equalities["heel on the ground at the strike [m]"][0] == pytest.approx(kin.point("swing_heel")[1].value,
                                                                                     abs=1e-12)
    q, v, _ = system.reset(2, x_minus[:n], x_minus[n:])
    after = output_state(RobotKinematics(robot, q, v), g, g.outputs_of(0), p0)
    assert np.allclose(ev.equalities["(RC2) y2 of v+ after the heel strike"], [y.value for y in after.y2], atol=1e-12)
    assert np.allclose(ev.equalities["(RC3) d y2 of v+ after the heel strike"], [y.rate for y in after.y2],
                       atol=1e-10)
    loop = ClosedLoop(system, g, 10.0)
    x_p = _flow_to_hip(loop, 0, np.concatenate([q, v]), p0, float(x0[k + 2]))
    assert np.max(np.abs(x_p[1:] - ev.states["end of v+"][1:])) < 1e-6         # up to the frame's x origin
    q_i, v_i, _ = system.reset(0, x_p[:n], x_p[n:])
    x_vi = _flow_to_hip(loop, 1, np.concatenate([q_i, v_i]), p0, float(x0[k + 1]))
    assert np.max(np.abs(x_vi[1:] - ev.states["end of v^i"][1:])) < 1e-6
    assert ev.equalities["(RC1) heel normal force at the end of v^i [N]"][0] == pytest.approx(
        loop.guard(1, x_vi, p0, None) / 100.0, abs=1e-6)
    strike = solve_ivp(lambda _t, x: loop.evaluate(2, x, p0, None).xdot, (0.0, 2.0), x_vi, method="DOP853",
                       rtol=1e-11, atol=1e-11, events=_heel_strike(robot))
    residual = ev.equalities["periodicity: the step ends at x^- (coordinates [rad], rates [rad/s])"]
    assert np.max(np.abs(residual - (problem.reduced_state(strike.y_events[0][0]) - x0[k + 3:]))) < 1e-6


def _heel_strike(robot):
    def event(_t, x):
        return robot.point_position(x[:robot.nq], "swing_heel")[1]
    event.terminal, event.direction = True, -1.0
    return event


def test_unsolved_hio_problem_fails_with_the_domain_and_no_artifact(tmp_path: Path):
    out = tmp_path / "amber2.optimize.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), "--robot", "amber2",
                                      "--max-iterations", "1", "--restore-evaluations", "2", "--workers", "1",
                                      "--from-scratch", "-o", str(out)])
    assert result.exit_code != 0
    assert "domain 'pre_impact'" in result.output and "RC" in result.output
    assert not out.exists()


def test_the_shipped_gait_meets_every_constraint():
    """robots/amber2/gait_subject_mean.yaml is a solution: equalities below 1e-6, every margin >= -1e-6
    (its hip positions at the domain ends re-read from a simulated step)."""
    problem, x = shipped_problem()
    equalities, inequalities = problem.named(x)
    assert max(equalities.values()) < 1e-6, equalities
    assert min(inequalities.values()) > -1e-6, inequalities       # the solver tolerance


def test_difference_jacobians_do_not_depend_on_the_worker_count():
    """Each column's Newton solves start from the base point's (the problem's warm starts), so the
    constraint Jacobian on 2 worker processes is the one on 1 to rounding; before, each worker
    started from the column it had evaluated last (4e-5 relative apart, measured)."""
    jacobians = []
    for workers in (1, 2):
        problem, x = new_shipped_problem()
        with DifferenceJacobians(problem, FD_STEP, workers) as jac:
            jacobians.append(np.vstack(jac.both(x)))
    scale = np.maximum(np.abs(jacobians[0]), 1.0)
    assert np.max(np.abs(jacobians[1] - jacobians[0]) / scale) < 1e-9


def _rows(problem: HIOProblem, prefix: str) -> np.ndarray:
    """Indices of the equality rows whose name starts with ``prefix``."""
    names = [name for name, size in problem._layout()[0] for _ in range(size)]
    return np.array([k for k, name in enumerate(names) if name.startswith(prefix)])


def test_the_designed_step_has_the_poincare_map_of_the_simulated_one(tmp_path: Path):
    """The HIO constraints' Jacobian holds the Poincare map of the closed loop: the periodicity rows
    are P(x^-) - x^- with the domain ends (alpha_phip^v+, alpha_phip^vi) at the guards (the toe-strike
    and heel-force rows); eliminating them, DP = I + dF/dz - dF/dp (dG/dp)^-1 dG/dz. Its largest
    eigenvalue magnitudes are those `hzd stability` finds by simulating (central differences in its
    own chart): independent derivations of the same map (the designed step's closed forms and the
    simulator)."""
    problem, x = new_shipped_problem()
    with DifferenceJacobians(problem, FD_STEP, 2) as jac:
        Je, _ = jac.both(x)
    n = problem.n_alpha
    z = np.arange(n + 3, x.size)                          # x^-: reduced coordinates and rates
    p = np.array([n + 2, n + 1])                          # alpha_phip^v+, alpha_phip^vi
    per = _rows(problem, "periodicity")
    guards = np.concatenate([_rows(problem, "stance toe on the ground"), _rows(problem, "(RC1)")])
    F_z, F_p = Je[np.ix_(per, z)] + np.eye(z.size), Je[np.ix_(per, p)]
    G_z, G_p = Je[np.ix_(guards, z)], Je[np.ix_(guards, p)]
    designed = np.sort(np.abs(np.linalg.eigvals(F_z - F_p @ np.linalg.solve(G_p, G_z))))[::-1]
    simulated = run_stability(StabilityConfig(gait=SHIPPED_GAIT, verify=False, output=tmp_path / "s.h5"))
    magnitudes = simulated.result.magnitudes
    assert magnitudes[0] > 0.1
    assert np.allclose(designed[:3], magnitudes[:3], rtol=1e-3, atol=1e-4), (designed[:4], magnitudes[:4])


def test_the_cost_phase_fits_another_subject_on_the_constraints():
    """From the shipped gait (the mean subject's) a few steps of the cost phase on subject 1's data
    (the composite-step SQP, 20 evaluations, then the constraints again): cost (57) falls (by 1.9 %
    measured, 20.27 -> 19.887, the same on every run: the first steps learn the constraints' curvature) and every
    constraint holds to the solver tolerance."""
    problem, x0 = new_shipped_problem(SUBJECT)
    result = problem.solve(x0, max_iterations=20, workers=2, zhao_first=False)
    assert result.success, result.message
    assert result.cost < 0.99 * problem.cost(x0), (result.cost, problem.cost(x0))
    assert "constraints again: constraints hold" in result.message, result.message


def test_warm_started_optimize_writes_an_artifact_simulate_reads(tmp_path: Path):
    out = tmp_path / "amber2.optimize.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(MEAN), "--robot", "amber2", "--epsilon", "10",
                                      "--start", str(SHIPPED_GAIT), "--max-iterations", "0", "--workers", "1",
                                      "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["success"] and summary["max_equality"] < 1e-6 and summary["worst_inequality"] >= -1e-8
    spec = load_gait(out)
    assert spec.actuation == "multi_domain" and spec.initial_state.shape == (18,)
    assert np.max(np.abs(spec.initial_state - load_gait(SHIPPED_GAIT).initial_state)) < 1e-6
    with h5py.File(out) as h5:
        assert h5.attrs["multi_domain"] and "periodicity" in " ".join(h5["constraints/equalities"].attrs)
        assert h5["human/theta_sk/data"].shape == h5["human/t"].shape
    again = CliRunner().invoke(hzd, ["simulate", str(out), "--steps", "2", "-o", str(tmp_path / "s.h5")])
    assert again.exit_code == 0, again.output
    assert "admissible" in again.output


@pytest.mark.parametrize("fmt", ["h5", "csv", "yaml"])
def test_export_of_the_multi_domain_gait_is_its_closed_loop_step(fmt, tmp_path: Path):
    """export-trajectory on AMBER2: one step through the three domains in order, labelled, ending at
    x^- again (the designed step is the closed loop's), torques within the bounds; every format reads back."""
    from hzd_cli.io.trajectory_file import read_trajectory
    target = tmp_path / f"amber2.{fmt}"
    result = CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", fmt, "-o", str(target)])
    assert result.exit_code == 0, result.output
    traj = read_trajectory(target)
    assert traj.domain is not None and list(np.unique(traj.domain)) == [0, 1, 2]
    assert np.all(np.diff(traj.domain) >= 0) and np.all(np.diff(traj.t) >= 0)
    x_minus = load_gait(SHIPPED_GAIT).initial_state
    n = amber2().robot.nq
    assert np.max(np.abs(traj.q[-1][1:] - x_minus[1:n])) < 1e-6             # up to the frame's x origin
    assert np.max(np.abs(traj.v[-1] - x_minus[n:])) < 1e-5
    assert np.max(np.abs(traj.u)) <= 150.0
    assert traj.domain_names == ["post_impact", "intermediate", "pre_impact"]


def test_pd_tracking_of_the_exported_multi_domain_step_walks(tmp_path: Path):
    """simulate --controller pd on AMBER2: Zhao's (54) with feed-forward in each domain, on that
    domain's part of the exported step, walks the gait again (same steps, admissible, errors ~0),
    although the heel's force vanishes a little after its nominal phase (the reference goes on)."""
    traj = tmp_path / "amber2.csv"          # the CSV's header names the domains, as h5 and yaml do
    assert CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", "csv",
                                    "-o", str(traj)]).exit_code == 0
    result = CliRunner().invoke(hzd, ["simulate", str(SHIPPED_GAIT), "--controller", "pd", "--trajectory", str(traj),
                                      "--steps", "2", "-o", str(tmp_path / "pd.h5"), "--json"])
    assert result.exit_code == 0, result.output
    m = json.loads(result.output)
    assert m["steps"] == 2 and m["contact_violations"] == 0 and m["min_normal_force"] > 4.0
    assert max(m["tracking_rms"].values()) < 1e-6


def test_pd_tracking_refuses_a_trajectory_of_another_cycle(tmp_path: Path):
    """A single-domain trajectory cannot drive a three-domain gait: one error naming the file, no artifact."""
    traj = tmp_path / "amber2.yaml"
    assert CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", "yaml",
                                    "-o", str(traj)]).exit_code == 0
    data = yaml.safe_load(traj.read_text())
    data["domains"] = ["a", "b", "c"]
    traj.write_text(yaml.safe_dump(data))
    out = tmp_path / "pd.h5"
    result = CliRunner().invoke(hzd, ["simulate", str(SHIPPED_GAIT), "--controller", "pd", "--trajectory", str(traj),
                                      "-o", str(out)])
    assert result.exit_code != 0 and str(traj) in result.output and "domains" in result.output
    assert not out.exists()


def test_amber2_starts_from_its_shipped_gait_unless_told_otherwise(tmp_path: Path):
    """The robot YAML's start: is the default start; --start overrides it, --from-scratch drops it
    (the human fit), and a start gait without its state on the guard is refused naming 'start'."""
    from hzd_cli.errors import ConfigError
    from hzd_cli.stages.optimize import OptimizeConfig
    from hzd_cli.stages.optimize_multi_domain import warm_start
    system = amber2()
    default = warm_start(OptimizeConfig(subject=MEAN, robot="amber2"), system)
    assert default is not None and np.allclose(default.initial_state, load_gait(SHIPPED_GAIT).initial_state)
    assert warm_start(OptimizeConfig(subject=MEAN, robot="amber2", from_scratch=True), system) is None
    data = yaml.safe_load(SHIPPED_GAIT.read_text())
    data.pop("initial_state")
    other = tmp_path / "no_state.yaml"
    other.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as error:
        warm_start(OptimizeConfig(subject=MEAN, robot="amber2", start=other), system)
    assert error.value.key == "start"
