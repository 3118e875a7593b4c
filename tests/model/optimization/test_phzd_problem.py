"""The PHZD optimization of Ames 2011: its optimum satisfies Theorem 1 and is the fixed point of
the simulated step; the full-HZD variant keeps y1 through the impact; the constraint Jacobians
SLSQP gets (the under-actuated problem's, every row) are exact."""

import copy

import numpy as np
import pytest

from hzd_cli.io.gait_file import closed_loop_of, load_gait
from hzd_cli.model.optimization.phzd_problem import INFEASIBLE_VALUE, MAX_RATE, OptimizationResult, PHZDProblem
from hzd_cli.model.optimization.walking_rates import rate_bounds
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.zero_dynamics.closed_form_periodicity import ClosedFormPeriodicity
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO
from tests.support.under_actuated import subject1_full_hzd, subject1_under_actuated

SUBJECT = REPO / "data" / "subject1.csv"
#: Relative difference step: the clearance and periodicity rows come from Newton solutions accurate to ~1e-11,
#: which at a step of 1e-5 costs the differences ~3e-6 (relative to the row's largest entry), at 3e-5 ~1e-6.
STEP = 3e-5
#: Largest accepted error of a Jacobian row relative to its largest entry (measured: 7e-7 on a clearance row,
#: below 5e-8 on the others).
TOLERANCE = 2e-6


def test_optimum_satisfies_theorem_1(optimized):
    result, _ = optimized
    p = result.result.point
    assert np.max(np.abs(p.c1)) < 1e-8 and np.max(np.abs(p.c2)) < 1e-8
    assert p.c3 < 0
    assert 0 < p.tau_end <= result.data.duration + 1e-12
    assert result.result.correlations["p_hip"] > 0.99


def test_simulated_step_lands_on_the_guard_at_vartheta(optimized):
    _, path = optimized
    spec = load_gait(path)
    loop = closed_loop_of(spec)
    x_end = Simulator(loop, Tolerances(1e-11, 1e-11)).run(spec.initial_state, 1, record=False).step_ends[0]
    n = loop.n
    dq = x_end[:n] - spec.initial_state[:n]
    dq[0] = 0.0                                 # one step further along x
    assert np.max(np.abs(dq)) < 1e-6
    assert np.max(np.abs(x_end[n:] - spec.initial_state[n:])) < 1e-6


@pytest.mark.slow
def test_full_hzd_variant_keeps_y1_through_impact_and_its_gait_walks(tmp_path):
    """(C2') and (C2) hold at the solution of subject 1 (one start). Its swing foot meets the ground at
    tau(vartheta) at the strike-speed margin (0.05 m/s) and its walking functions lift it again within a
    millisecond, inside one integration step: the simulator used to miss that strike and run on to pull on
    the ground at 0.93 s, and the stage refused the gait. Under full HZD the hip's speed is held, so the
    simulated step lasts tau(vartheta) and returns to x^-."""
    problem = subject1_full_hzd()
    result = problem.solve(problem.template, starts=1, tolerance=1e-8)
    assert abs(result.point.c2_full) < 1e-8 and np.max(np.abs(result.point.c2)) < 1e-8
    out = tmp_path / "full.h5"
    written = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, hzd="full", output=out))
    assert out.is_file() and written.simulated_difference < 1e-6
    assert written.simulated_step_time == pytest.approx(written.result.point.tau_end, abs=1e-6)


@pytest.fixture(scope="module")
def under_actuated():
    """Subject 1's under-actuated Theorem-1 problem (with (C2') and a step length, so that every row is there)."""
    p = subject1_under_actuated()
    return PHZDProblem(p.constraints, p.data, p.template, full_hzd=True,
                       periodicity=ClosedFormPeriodicity(p.zero_dynamics), step_length=0.6)


def test_each_solve_starts_without_the_step_time_row_a_solve_before_posed(monkeypatch):
    """The row is a re-solve's (ClosedFormPeriodicity.time_row): a problem solved again starts without it."""
    p = subject1_under_actuated()
    periodicity = ClosedFormPeriodicity(p.zero_dynamics, max_duration=1.0)
    problem = PHZDProblem(p.constraints, p.data, p.template, periodicity=periodicity)
    periodicity.time_row = True
    posed = []

    def solved(start, *args):
        posed.append(periodicity.timed)
        return OptimizationResult(start, None, 0.0, {}, {}, True, "stub", 1, 0, 0.0)

    monkeypatch.setattr(problem, "_solve", solved)
    monkeypatch.setattr(problem, "violation", lambda x: 0.0)
    monkeypatch.setattr(periodicity, "too_slow", lambda gait, point: False)
    problem.solve(problem.template, starts=1)
    assert posed == [False]


@pytest.mark.parametrize("speed", [None, 1.1])
def test_the_constraint_jacobians_slsqp_gets_agree_with_central_differences(under_actuated, speed):
    """Every equality and inequality row, the periodicity and clearance at the dense fractions among them."""
    problem = copy.copy(under_actuated)
    problem.speed = speed
    x0 = problem.template.vector()
    x = x0 * (1.0 + 0.01 * np.random.default_rng(2).standard_normal(x0.size))
    steps = STEP * np.maximum(1.0, np.abs(x))
    for values, jacobian in [(problem.equalities, problem.equality_jacobian),
                             (problem.inequalities, problem.inequality_jacobian)]:
        assert np.all(np.abs(values(x)) != INFEASIBLE_VALUE)
        differences = np.stack([(values(x + h * e) - values(x - h * e)) / (2 * h)
                                for h, e in zip(steps, np.eye(x.size))], axis=1)
        exact = jacobian(x)
        assert exact.shape == differences.shape
        scale = np.maximum(np.max(np.abs(differences), axis=1, keepdims=True), 1e-3)
        assert np.max(np.abs(exact - differences) / scale) < TOLERANCE


def test_the_rate_bounds_hold_each_damped_functions_frequencies_and_decay_rates_only():
    """+-MAX_RATE on a2 and a4 of a CWF and on a2, a4 and a6 of an ECWF (the gait vector's layout: v_hip,
    then each output's parameters); v_hip, the amplitudes and the offsets are free."""
    gait = Gait("p_hip", 0.9, ("theta_sk", "theta_hip"), {"theta_sk": "cwf", "theta_hip": "ecwf"},
                {"theta_sk": np.ones(5), "theta_hip": np.ones(7)})
    lower, upper = rate_bounds(gait, MAX_RATE)
    bounded = [2, 4, 7, 9, 11]                 # CWF a2, a4 (x 1..5), ECWF a2, a4, a6 (x 6..12)
    assert np.array_equal(np.flatnonzero(np.isfinite(upper)), bounded)
    assert np.all(upper[bounded] == MAX_RATE) and np.all(lower[bounded] == -MAX_RATE)
    assert np.all(np.isinf(lower[[0, 1, 3, 5, 6, 8, 10, 12]]))
