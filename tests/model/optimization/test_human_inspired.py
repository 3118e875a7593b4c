"""The HIO constructions of Zhao Appendix A on AMBER2 (RC1-RC11), checked independently: the
constraint chain against an integration of the closed loop, the shipped gait as a solution, the
constraints' Jacobian as the Poincare map, the cost phase on another subject."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.optimization.human_inspired import HIOProblem
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.stages.stability import StabilityConfig, run_stability
from tests.support.amber2 import (
    SHIPPED_GAIT,
    SHIPPED_JACOBIANS,
    SUBJECT,
    amber2,
    flow_to_hip,
    new_shipped_problem,
    shipped_problem,
)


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
    x_p = flow_to_hip(loop, 0, np.concatenate([q, v]), p0, float(x0[k + 2]))
    assert np.max(np.abs(x_p[1:] - ev.states["end of v+"][1:])) < 1e-6         # up to the frame's x origin
    q_i, v_i, _ = system.reset(0, x_p[:n], x_p[n:])
    x_vi = flow_to_hip(loop, 1, np.concatenate([q_i, v_i]), p0, float(x0[k + 1]))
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


def test_the_shipped_gait_meets_every_constraint():
    """robots/amber2/gait_subject_mean.yaml is a solution: equalities below 1e-6, every margin >= -1e-6
    (its hip positions at the domain ends re-read from a simulated step)."""
    problem, x = shipped_problem()
    equalities, inequalities = problem.named(x)
    assert max(equalities.values()) < 1e-6, equalities
    assert min(inequalities.values()) > -1e-6, inequalities       # the solver tolerance


def _rows(problem: HIOProblem, prefix: str) -> np.ndarray:
    """Indices of the equality rows whose name starts with ``prefix``."""
    names = [name for name, size in problem._layout()[0] for _ in range(size)]
    return np.array([k for k, name in enumerate(names) if name.startswith(prefix)])


@pytest.mark.slow
@pytest.mark.xdist_group(SHIPPED_JACOBIANS)
def test_the_designed_step_has_the_poincare_map_of_the_simulated_one(shipped_jacobians, tmp_path: Path):
    """The HIO constraints' Jacobian holds the Poincare map of the closed loop: the periodicity rows
    are P(x^-) - x^- with the domain ends (alpha_phip^v+, alpha_phip^vi) at the guards (the toe-strike
    and heel-force rows); eliminating them, DP = I + dF/dz - dF/dp (dG/dp)^-1 dG/dz. Its largest
    eigenvalue magnitudes are those `hzd stability` finds by simulating (central differences in its
    own chart): independent derivations of the same map (the designed step's closed forms and the
    simulator)."""
    problem, x, Je, _ = shipped_jacobians
    n = problem.n_alpha
    z = np.arange(n + 3, x.size)                          # x^-: reduced coordinates and rates
    p = np.array([n + 2, n + 1])                          # alpha_phip^v+, alpha_phip^vi
    per = _rows(problem, "periodicity")
    guards = np.concatenate([_rows(problem, "stance toe on the ground"), _rows(problem, "(RC1)")])
    F_z, F_p = Je[np.ix_(per, z)] + np.eye(z.size), Je[np.ix_(per, p)]
    G_z, G_p = Je[np.ix_(guards, z)], Je[np.ix_(guards, p)]
    designed = np.sort(np.abs(np.linalg.eigvals(F_z - F_p @ np.linalg.solve(G_p, G_z))))[::-1]
    simulated = run_stability(StabilityConfig(gait=SHIPPED_GAIT, verify=False, rtol=1e-8, atol=1e-8,
                                              output=tmp_path / "s.h5"))
    magnitudes = simulated.result.magnitudes
    assert magnitudes[0] > 0.1
    assert np.allclose(designed[:3], magnitudes[:3], rtol=1e-3, atol=1e-4), (designed[:4], magnitudes[:4])


@pytest.mark.long
def test_the_cost_phase_fits_another_subject_on_the_constraints():
    """From the shipped gait (the mean subject's) a few steps of the cost phase on subject 1's data
    (the composite-step SQP, 12 evaluations, then the constraints again): cost (57) falls by more
    than 0.5 % (by 1.06 % with these 12, 1.9 % with 20: the first steps learn the constraints'
    curvature) and every constraint holds to the solver tolerance (1e-5 here: the restorations then
    aim at 1e-7, which the shipped gait meets, so the first phase needs no Jacobian).

    In ``make test-long``: it takes both cores for 35-45 s (difference Jacobians on two workers), a
    tenth of the suite, for a method that is no robot's default; the SQP itself is checked on small
    problems in test_constrained_least_squares.py."""
    problem, x0 = new_shipped_problem(SUBJECT)
    result = problem.solve(x0, max_iterations=12, workers=2, zhao_first=False, tolerance=1e-5)
    assert result.success, result.message
    assert result.cost < 0.995 * problem.cost(x0), (result.cost, problem.cost(x0))
    assert "constraints again: constraints hold" in result.message, result.message
