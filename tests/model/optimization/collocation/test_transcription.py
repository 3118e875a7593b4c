"""The transcribed gait problem: exact derivatives, a simulated step meets its rows, meshes, a solve."""

from __future__ import annotations

import warnings
from dataclasses import replace
from functools import lru_cache

import numpy as np
import pytest

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.initial_guess import from_closed_loop
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.derivative_check import check_derivatives
from hzd_cli.model.optimization.design_check import (
    CHECK_TOLERANCES,
    STEP_TOLERANCE,
    check_design,
    simulate_design,
    state_difference,
)
from hzd_cli.model.optimization.gait_design import read_design
from hzd_cli.model.optimization.gait_search import search_gait
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.outputs.definitions import parse_output_selection
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import angular_momentum_about
from tests.support.amber2 import MEAN, NAMES, SHIPPED_GAIT, amber2
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"
#: The kneed biped without ankle torque (Ames Sect. 6): Ames 2011's problem has no friction cone
#: and no torque bound.
KNEED = TranscriptionSettings(epsilon=20.0, friction=False, torque_scale=None, force_margin=0.0, max_duration=0.8)


@lru_cache(maxsize=None)
def kneed() -> tuple[HybridSystem, HumanReference]:
    subject = read_subject_csv(SUBJECT)
    robot = RobotChoice.resolve("kneed_biped", SUBJECT, None, "ames").build()
    return HybridSystem(robot, "under"), HumanReference.of(subject, parse_output_selection("Y1"), "cwf", robot)


def kneed_transcription(intervals: int, strike_speed: float | None = None) -> GaitTranscription:
    system, reference = kneed()
    settings = replace(KNEED, intervals=(intervals,), max_step_time=reference.data.duration, strike_speed=strike_speed)
    template = reference.template(system)
    guess = reference.scratch(system, template, settings.fractions_of(system))
    return GaitTranscription(system, template, settings, reference.cost, guess)


@lru_cache(maxsize=None)
def amber2_reference() -> HumanReference:
    return HumanReference.of(read_subject_csv(MEAN), NAMES, "ecwf", amber2().robot)


@lru_cache(maxsize=None)
def amber2_transcription(intervals: tuple[int, ...], friction_margin: float = 0.0) -> GaitTranscription:
    """The mean subject's problem (eps = 10, Zhao Appendix A) started from the shipped gait's step."""
    spec, reference = load_gait(SHIPPED_GAIT), amber2_reference()
    settings = TranscriptionSettings(epsilon=10.0, intervals=intervals, min_step_length=0.2,
                                     max_step_time=2 * reference.data.duration, friction_margin=friction_margin)
    guess = from_closed_loop(ClosedLoop(amber2(), spec.gait, 10.0), spec.initial_state, settings.fractions_of(amber2()))
    return GaitTranscription(amber2(), reference.template(amber2()), settings, reference.cost, guess)


def nudged(tr: GaitTranscription, seed: int = 0) -> np.ndarray:
    """The start moved by 1e-3 of each variable's scale: a point where no row is at a kink."""
    return tr.x0 + 1e-3 * np.random.default_rng(seed).standard_normal(tr.n)


def assert_row_derivatives(row_of, z: np.ndarray) -> None:
    """Each dense derivative block of the one-row group ``row_of(z)`` equals central differences."""
    for _, cols, block, dense in row_of(z).parts:
        assert dense
        for k, col in enumerate(cols):
            h = 1e-6 * max(1.0, abs(z[col]))
            ahead, behind = z.copy(), z.copy()
            ahead[col] += h
            behind[col] -= h
            difference = (row_of(ahead).values[0] - row_of(behind).values[0]) / (2.0 * h)
            assert block[0, k] == pytest.approx(difference, abs=1e-6)


def test_kneed_biped_derivatives_match_central_differences() -> None:
    tr = kneed_transcription(3)
    worst = check_derivatives(tr, nudged(tr))
    assert worst.error < 1e-5, worst


def test_the_trailing_foot_rises_after_the_impact_by_a_row_with_exact_derivatives() -> None:
    """The kneed biped's strike releases its stance foot: one row, the foot's vertical velocity at
    (q-, v+) against lift_speed; with v+ the plastic impact's it is what the simulator records for
    that impact; each derivative block equals central differences of that row alone. AMBER2's
    impacts release no contact (the heel strike holds the trailing toe): no such row."""
    tr = kneed_transcription(3)
    name = "released contacts lift off after the impact after single_support (impact model) [m/s]"

    def lift_row(z: np.ndarray):
        (row,) = [g for g in tr.groups(z) if g.name == name]
        return row

    z = tr.physical(nudged(tr))
    row = lift_row(z)
    assert row.values.size == 1 and row.lower[0] == KNEED.lift_speed == 0.02
    assert_row_derivatives(lift_row, z)
    q, v = tr.layout.values(z, "q[0]")[-1], tr.layout.values(z, "v[0]")[-1]
    _, _, impact = tr.system.reset(0, q, v)
    at_impact = z.copy()
    tr.layout.values(at_impact, "v_plus[0]")[:] = impact.v_plus
    recorded = Simulator(ClosedLoop(tr.system, tr.gait(z), 20.0)).lift_off_speeds(0, q, impact)
    assert lift_row(at_impact).values[0] == pytest.approx(recorded["stance_foot"], abs=1e-12)
    amber = amber2_transcription((2, 2, 2))
    assert not [g for g in amber.groups(amber.z0) if g.name.startswith("released contacts")]


def test_strike_speed_bounds_the_striking_foots_descent_by_a_row_with_exact_derivatives() -> None:
    """With ``strike_speed`` the guard gets a second rate row: the swing foot's vertical velocity at
    the domain's last point, at least -strike_speed; its value is the rate of the foot's height
    along v (central differences of positions), and each derivative block equals central
    differences of that row. Without it (the default) there is no such row."""
    name = "guard of single_support struck at most at strike_speed (gentle strike) [m/s]"
    plain, tr = kneed_transcription(3), kneed_transcription(3, strike_speed=0.3)

    def strike_row(z: np.ndarray):
        (row,) = [g for g in tr.groups(z) if g.name == name]
        return row

    z = tr.physical(nudged(tr))
    row = strike_row(z)
    assert row.values.size == 1 and row.lower[0] == -0.3 and row.upper[0] == np.inf
    assert_row_derivatives(strike_row, z)
    q, v = tr.layout.values(z, "q[0]")[-1], tr.layout.values(z, "v[0]")[-1]
    h = 1e-6
    heights = [tr.robot.point_position(q + s * h * v, "swing_ankle")[1] for s in (1.0, -1.0)]
    assert row.values[0] == pytest.approx((heights[0] - heights[1]) / (2.0 * h), abs=1e-8)
    assert not [g for g in plain.groups(plain.z0) if g.name == name]


def test_max_eigenvalue_bounds_delta_squared_by_a_row_with_exact_derivatives() -> None:
    """With ``max_eigenvalue`` r the step gets one row, r L-^2 - L+^2 with L the angular momenta about
    the stance contact at the step's last and first points (pinocchio.computeCentroidalMomentum here,
    the row's own values come from the centroidal dynamics derivatives); its derivative blocks equal
    central differences, and the whole NLP's derivatives hold with it. Without it there is no row."""
    name = "restricted Poincare eigenvalue delta^2 at most 0.6 (Ames 2011 Sect. 6) [kg^2 m^4/s^2]"
    system, reference = kneed()
    settings = replace(KNEED, intervals=(3,), max_step_time=reference.data.duration, max_eigenvalue=0.6)
    template = reference.template(system)
    tr = GaitTranscription(system, template, settings, reference.cost,
                           reference.scratch(system, template, settings.fractions_of(system)))

    def eigenvalue_row(z: np.ndarray):
        (row,) = [g for g in tr.groups(z) if g.name == name]
        return row

    z = tr.physical(nudged(tr))
    row = eigenvalue_row(z)
    assert row.values.size == 1 and row.lower[0] == 0.0 and row.upper[0] == np.inf
    robot = tr.robot
    point = robot.description.contacts[system.domains[0].contacts[0]].point
    momenta = []
    for q, v in ((tr.layout.values(z, "q[0]")[-1], tr.layout.values(z, "v[0]")[-1]),
                 (tr.layout.values(z, "q[0]")[0], tr.layout.values(z, "v[0]")[0])):
        momenta.append(angular_momentum_about(robot, q, v, robot.point_position(q, point)))
    assert row.values[0] == pytest.approx(0.6 * momenta[0] ** 2 - momenta[1] ** 2, rel=1e-9, abs=1e-12)
    assert_row_derivatives(eigenvalue_row, z)
    assert check_derivatives(tr, nudged(tr)).error < 1e-5
    assert not [g for g in kneed_transcription(3).groups(kneed_transcription(3).z0) if g.name == name]


def test_amber2_derivatives_match_central_differences() -> None:
    """Three domains: heel-toe contacts, a minor and a major impact, friction cones, clearance."""
    tr = amber2_transcription((2, 2, 2))
    worst = check_derivatives(tr, nudged(tr), gradient=False)
    assert worst.error < 1e-5, worst
    assert tr.assembly.rows.size < 0.1 * tr.n * tr.m                      # the Jacobian is sparse


def test_a_friction_margin_narrows_every_cone_by_that_fraction_of_mu_with_exact_derivatives() -> None:
    """The back-off's friction margin m: |F_x| <= (1 - m) mu F_z. Each cone is a pair of rows (mu F_z + F_x,
    mu F_z - F_x) / W: their sum shrinks by 1 - m, their difference stays."""
    plain, narrow = amber2_transcription((2, 2, 2)), amber2_transcription((2, 2, 2), friction_margin=0.03)

    def cones(tr: GaitTranscription):
        return [g for g in tr.groups(tr.z0) if g.name.startswith("friction cones")]

    assert len(cones(narrow)) == 3 and all(g.values.size for g in cones(narrow))
    for a, b in zip(cones(plain), cones(narrow)):
        assert np.allclose(b.values[0::2] + b.values[1::2], 0.97 * (a.values[0::2] + a.values[1::2]), atol=1e-14)
        assert np.allclose(b.values[0::2] - b.values[1::2], a.values[0::2] - a.values[1::2], atol=1e-14)
    worst = check_derivatives(narrow, nudged(narrow), gradient=False)
    assert worst.error < 1e-5, worst


def test_a_simulated_step_meets_every_row_but_the_discretization() -> None:
    """The shipped gait's simulated step: the rows of the closed loop, the impacts, the PHZD and
    periodicity hold to the integrator's accuracy; only the Hermite-Simpson defects are left."""
    tr = amber2_transcription((8, 8, 8))
    violations = tr.named_violations(tr.z0)
    defects = {k: v for k, v in violations.items() if k.startswith("Hermite-Simpson")}
    assert set(defects) == {f"Hermite-Simpson defects in {d.name}" for d in amber2().domains}
    assert max(defects.values()) < 1e-2
    others = {k: v for k, v in violations.items() if k not in defects}
    assert max(others.values()) < 1e-6, max(others.items(), key=lambda kv: kv[1])


def test_a_finer_mesh_shrinks_the_defects_of_a_simulated_step() -> None:
    """Hermite-Simpson is fourth order: doubling the intervals divides the defects by about 16."""
    coarse, fine = amber2_transcription((4, 4, 4)), amber2_transcription((8, 8, 8))

    def defect(tr: GaitTranscription) -> float:
        return max(v for k, v in tr.named_violations(tr.z0).items() if k.startswith("Hermite-Simpson"))

    assert defect(fine) < defect(coarse) / 6.0


@pytest.mark.slow
def test_the_kneed_biped_without_ankle_torque_gets_a_gait_from_its_fit() -> None:
    """From the subject's fit alone: a design that meets every row, no closer to the data than the
    unconstrained fit (the cost (11) of the fit is a lower bound), within the duration bound."""
    system, reference = kneed()
    settings = replace(KNEED, intervals=(8,), max_step_time=reference.data.duration)
    design = search_gait(system, reference, settings, IpoptOptions(tol=1e-6, limited_memory_max_history=20,
                                                                  progress_every=0))
    assert design.feasible, design.worst()
    start = kneed_transcription(8)
    assert design.cost >= start.cost(start.z0)[0] - 1e-9
    assert 0.0 < design.steps[0].duration <= settings.max_duration + 1e-9


def test_the_shipped_gait_read_as_a_design_is_its_simulated_step_and_a_moved_one_is_refused() -> None:
    """The shipped AMBER2 gait's simulated step, read as a design: each domain's simulated end is the
    designed one; a design off by more than the tolerance is refused with the reason named, and its
    Poincare map is not computed. (A check that passes, its map included, is CI's: `make
    reproduce-fast` designs AMBER2 from the fit and checks that design, zhao2016.py's design_checks;
    `make test-long` checks the own robot's.)"""
    tr = amber2_transcription((8, 8, 8))
    design = read_design(tr, tr.z0, "cost")
    loop = ClosedLoop(amber2(), design.gait, 10.0)
    simulated = Simulator(loop, CHECK_TOLERANCES).run(design.x_minus, 1).segments
    assert [len(simulated), len(design.steps)] == [3, 3]
    assert max(state_difference(loop, seg.x[-1], d.x[-1]) for seg, d in zip(simulated, design.steps)) < 1e-6
    alone = simulate_design(loop, design, steps=1)
    assert alone.simulated and not alone.linearized and alone.stability is None and alone.stability_error is None
    moved = replace(design, steps=[replace(design.steps[0], x=design.steps[0].x + 0.01), *design.steps[1:]])
    refused = check_design(loop, moved, steps=1)
    assert refused.state_difference >= 0.01 > STEP_TOLERANCE and not refused.passed and refused.stability is None
    assert "differs from the designed one" in refused.reason() and "not computed" in refused.stability_error
    assert not refused.simulated and not refused.linearized


def test_rows_without_a_value_at_a_far_point_are_nan_for_the_solver_to_step_back(monkeypatch) -> None:
    """A solver's far trial point can put a segment at zero length (atan2 of a zero jet) or overflow an
    exponent: the rows and the Jacobian are NaN there, not an exception that ends the solve."""
    tr = kneed_transcription(4)
    x = tr.x0 * 1.01

    def no_value(z):
        raise ZeroDivisionError("complex division by zero")

    monkeypatch.setattr(tr, "_groups", no_value)
    assert np.isnan(tr.constraints(x)).all() and np.isnan(tr.jacobian_values(x)).all()
    assert np.isfinite(tr.objective(x))


def test_a_far_trial_point_is_evaluated_without_a_warning() -> None:
    """IPOPT's trial points can overflow the walking functions' exponentials; the values say so (inf or
    NaN, which IPOPT steps back from), and nothing is printed on the user's terminal."""
    tr = kneed_transcription(4)
    far = tr.physical(tr.x0)
    tr.layout.values(far, "alpha")[:] *= 1e3
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        g, f = tr.constraints(far / tr.layout.scale), tr.objective(far / tr.layout.scale)
    assert not np.all(np.isfinite(g)) or not np.isfinite(f)


def test_the_walking_functions_rates_are_bounded_in_the_solvers_variables():
    """AMBER2's ECWF outputs: a2, a4 and a6 of each within +-max_rate (physical units, the layout's scale
    undone), v_hip within its speed range, every other parameter free; max_rate None: no rate bound."""
    tr = amber2_transcription((2, 2, 2))
    alpha = tr.layout["alpha"]
    cut = slice(alpha.start, alpha.start + alpha.size)
    lower, upper = (b[cut] * tr.layout.scale[cut] for b in (tr.lbx, tr.ubx))
    rates = [1 + 7 * k + j for k in range(len(tr.template.outputs)) for j in (1, 3, 5)]
    assert np.allclose(upper[rates], tr.settings.max_rate) and np.allclose(lower[rates], -tr.settings.max_rate)
    free = [i for i in range(1, alpha.size) if i not in rates]
    assert np.all(np.isinf(lower[free])) and np.all(np.isinf(upper[free])) and np.isfinite(upper[0])
    system, reference = amber2(), amber2_reference()
    unbounded = GaitTranscription(system, tr.template, replace(tr.settings, max_rate=None), reference.cost,
                                  from_closed_loop(ClosedLoop(system, load_gait(SHIPPED_GAIT).gait, 10.0),
                                                   load_gait(SHIPPED_GAIT).initial_state, tr.fractions))
    assert np.all(np.isinf(unbounded.ubx[cut][1:]))
