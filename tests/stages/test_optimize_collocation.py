"""The collocation artifact: a design written by the stage is a gait simulate walks, with its
transcribed step and the check's figures (the shipped AMBER2 gait's step read as a design)."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import ConfigError
from hzd_cli.io.gait_file import GaitSpec, load_gait
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.optimization.collocation.initial_guess import from_closed_loop
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.design_check import STEP_TOLERANCE, DesignCheck
from hzd_cli.model.optimization.gait_design import read_design
from hzd_cli.model.optimization.gait_search import refine
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.stages.optimize_collocation import CollocationOptimizeResult, intervals_of
from tests.support.amber2 import MEAN, NAMES, SHIPPED_GAIT, amber2
from tests.support.paths import REPO


def shipped_step(intervals: tuple[int, ...]):
    """AMBER2's system, shipped gait, mean-subject reference, settings, and its simulated step read as a design."""
    system, spec = amber2(), load_gait(SHIPPED_GAIT)
    reference = HumanReference.of(read_subject_csv(MEAN), NAMES, "ecwf", system.robot)
    settings = TranscriptionSettings(epsilon=10.0, intervals=intervals)
    guess = from_closed_loop(ClosedLoop(system, spec.gait, 10.0), spec.initial_state, settings.fractions_of(system))
    tr = GaitTranscription(system, reference.template(system), settings, reference.cost, guess)
    return system, spec, reference, settings, read_design(tr, tr.z0, reference.cost_label)


def test_a_written_design_is_a_gait_that_simulate_walks(tmp_path):
    system, spec, reference, settings, design = shipped_step((4, 4, 4))
    check = DesignCheck(1e-7, 1e-7, 3, None, None, None)
    out = CollocationOptimizeResult(GaitSpec(RobotChoice("amber2"), system.variant, design.gait, 10.0, None,
                                             design.x_minus, MEAN), design, check, reference,
                                    {n: 1.0 for n in NAMES}, list(system.robot.coordinates))
    path = tmp_path / "design.optimize.h5"
    out.write(path, {}, {"subject": MEAN})
    back = load_gait(path)
    assert np.allclose(back.initial_state, design.x_minus) and back.gait.outputs == spec.gait.outputs
    with h5py.File(path) as h5:
        assert h5.attrs["combination"] == "collocation" and h5.attrs["step_difference"] == pytest.approx(1e-7)
        for s in design.steps:
            assert h5[f"design/{s.name}/x"].shape == s.x.shape and h5[f"design/{s.name}"].attrs["duration"] > 0
    walked = CliRunner().invoke(hzd, ["simulate", str(path), "--steps", "1", "-o", str(tmp_path / "s.h5")])
    assert walked.exit_code == 0, walked.output


def test_intervals_are_one_count_or_one_per_domain():
    system = amber2()
    assert intervals_of(None, system) == () and intervals_of("5", system) == (5, 5, 5)
    assert intervals_of("6,10,8", system) == (6, 10, 8)
    for bad in ("6,10", "1", "x", "6,10,800"):
        with pytest.raises(ConfigError, match="intervals"):
            intervals_of(bad, system)


def test_refinement_moves_a_design_onto_twice_the_mesh_and_meets_every_row():
    system, spec, reference, settings, coarse = shipped_step((3, 4, 3))
    assert coarse.max_violation > 1e-4                       # the shipped step misses the coarse mesh's defects
    refined, finer = refine(system, reference, settings, coarse, IpoptOptions())
    assert finer.intervals == (6, 8, 6) and refined.size[0] > coarse.size[0]
    assert refined.feasible and refined.max_violation < 1e-8
    assert "refined onto 6,8,6 intervals" in refined.status
    moved = np.abs(refined.gait.vector() - spec.gait.vector()).max()
    assert 0 < moved < 0.05 and refined.cost == pytest.approx(coarse.cost, rel=0.05)


def test_where_the_projection_fails_the_refinement_solves_the_finer_mesh_from_the_simulated_step(monkeypatch):
    """A coarse design whose simulated step is too far from the finer mesh's rows for Newton's projection
    (here: a projection that gives up at once) is solved again there by IPOPT from that step."""
    from hzd_cli.errors import InfeasibleError
    from hzd_cli.model.optimization import gait_search
    from hzd_cli.model.optimization.constraint_projection import Projection

    system, spec, reference, settings, coarse = shipped_step((3, 4, 3))
    monkeypatch.setattr(gait_search, "project", lambda nlp, x0: Projection(x0, 1.0, 0, 0.0))
    refined, finer = refine(system, reference, settings, coarse, IpoptOptions(max_iter=200, tol=1e-6))
    assert finer.intervals == (6, 8, 6) and refined.feasible
    assert "solved again on 6,8,6 intervals from its simulated step" in refined.status
    assert refined.cost < coarse.cost and refined.iterations > 0
    with pytest.raises(InfeasibleError, match="did not survive the refinement onto 6,8,6 intervals"):
        refine(system, reference, settings, coarse, None)            # IPOPT not tried: the projection's answer


def test_a_design_whose_step_does_not_finish_is_refused_by_the_refinement_naming_the_domain(monkeypatch):
    """A design that failed its check may not finish its step (subject 3's did not reach the guard):
    the refinement raises InfeasibleError, so the stage goes on to its next start."""
    from hzd_cli.errors import InfeasibleError, SimulationError
    from hzd_cli.model.optimization import gait_search

    system, spec, reference, settings, coarse = shipped_step((3, 4, 3))

    def unfinished(*args):
        raise SimulationError("integration failed (Required step size is less than spacing between numbers.)",
                              step=0, time=1.1452, domain="pre_impact", reason="integration")

    monkeypatch.setattr(gait_search, "sampled_step", unfinished)
    with pytest.raises(InfeasibleError, match="did not finish a step to refine onto 6,8,6 intervals") as refused:
        refine(system, reference, settings, coarse, IpoptOptions())
    assert refused.value.domain == "pre_impact"

@pytest.mark.long
def test_the_under_actuated_kneed_biped_is_designed_from_its_fit_checked_and_written(tmp_path):
    """The same back-end serves a single domain without ankle torque: from subject 1's fit, the design
    passes the simulator's check (refined where the mesh is too coarse for it) and simulate walks it
    (about 25 s: in make test-long)."""
    gait = tmp_path / "under.optimize.h5"
    subject = str(REPO / "data" / "subject1.csv")
    designed = CliRunner().invoke(hzd, ["optimize", "--subject", subject, "--actuation", "under", "--method",
                                        "collocation", "--json", "-o", str(gait)])
    assert designed.exit_code == 0, designed.output
    summary = json.loads(designed.output)
    assert summary["method"] == "collocation" and summary["max_eigenvalue"] < 1.0
    assert summary["step_difference"] <= STEP_TOLERANCE
    walked = CliRunner().invoke(hzd, ["simulate", str(gait), "--steps", "5", "--json", "-o", str(tmp_path / "s.h5")])
    assert walked.exit_code == 0, walked.output


@pytest.mark.long
def test_bolt_designed_with_a_bound_on_delta_squared_is_as_stable_as_asked(tmp_path):
    """From Bolt's shipped gait (largest |lambda| 0.712) with --max-eigenvalue 0.6: the simulated
    Poincare map's largest eigenvalue, which the check computes by finite differences of simulated
    steps, is at most the bound the row put on delta^2 (about 50 s: in make test-long)."""
    gait = tmp_path / "bolt.optimize.h5"
    designed = CliRunner().invoke(hzd, ["optimize", "--robot", "bolt", "--subject", str(REPO / "data" / "subject1.csv"),
                                        "--start", str(REPO / "robots" / "bolt" / "gait_subject1.yaml"),
                                        "--max-eigenvalue", "0.6", "--json", "-o", str(gait)])
    assert designed.exit_code == 0, designed.output
    summary = json.loads(designed.output)
    assert summary["method"] == "collocation" and summary["step_difference"] <= STEP_TOLERANCE
    assert 0.5 < summary["max_eigenvalue"] <= 0.6 + 2e-3


class _Started(Exception):
    """What the stand-in for the solve raises, with the start it was given."""


class _NoBackground:
    """A stand-in for the reference subject's design in a second process: not needed here."""

    def __init__(self, *args, **kwargs):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


@pytest.mark.parametrize("options, subject, expected", [
    ({}, "subject_mean.csv", "design"),                 # the design's own subject
    ({}, "subject1.csv", "fit"),                        # another subject: from its own fit first
    ({"from_scratch": True}, "subject_mean.csv", "fit"),
    ({"start": SHIPPED_GAIT}, "subject_mean.csv", "start"),  # --start wins
])
def test_amber2_starts_from_its_robot_yaml_design_unless_told_otherwise(monkeypatch, options, subject, expected):
    """`hzd optimize --robot amber2`: the mean subject from the robot YAML's design: (the solve from a
    fit is path-dependent, docs/collocation.md); --from-scratch and other subjects from the fit; --start
    from that gait."""
    from hzd_cli.stages import optimize_collocation as stage
    from hzd_cli.stages.optimize import OptimizeConfig, run_optimize

    def solve(config, system, reference, settings, options, guess, same_cost=True):
        loaded = {"design": load_gait(REPO / "robots" / "amber2" / "design_subject_mean.yaml"),
                  "start": load_gait(SHIPPED_GAIT)}
        kind = "fit" if guess is None else next(k for k, g in loaded.items()
                                                if np.isclose(guess.gait.v_hip, g.gait.v_hip, rtol=1e-12))
        raise _Started(kind)

    monkeypatch.setattr(stage, "_checked", solve)
    monkeypatch.setattr(stage, "BackgroundSearch", _NoBackground)
    config = OptimizeConfig(robot="amber2", subject=REPO / "data" / subject, **options)
    with pytest.raises(_Started) as started:
        run_optimize(config)
    assert started.value.args[0] == expected


def test_a_failed_design_from_the_robot_yaml_design_falls_back_to_the_fit(monkeypatch):
    """Where the solve from the robot YAML's design fails (subject 5's refinement did), the stage
    designs from the fit, as without a design."""
    from hzd_cli.errors import InfeasibleError
    from hzd_cli.stages import optimize_collocation as stage
    from hzd_cli.stages.optimize import OptimizeConfig, run_optimize

    def solve(config, system, reference, settings, options, guess, same_cost=True):
        if guess is not None:
            raise InfeasibleError("the design from the robot YAML's design failed", domain="pre_impact")
        raise _Started("fit")

    monkeypatch.setattr(stage, "_checked", solve)
    with pytest.raises(_Started, match="fit"):
        run_optimize(OptimizeConfig(robot="amber2", subject=MEAN))


@pytest.mark.parametrize("second, stable, kept, maps", [
    (4.0, True, 4.0, ["check 2"]),                  # the restart is cheaper: it is the design
    (6.0, True, 5.0, ["check 1"]),                  # dearer: the first design stays
    (None, True, 5.0, ["check 1"]),                 # refused: the first design stays
    (4.0, False, 5.0, ["check 2", "check 1"]),      # cheaper but unstable: the first design stays
])
def test_a_stopped_solve_is_restarted_from_its_design_and_the_cheaper_stable_design_kept(monkeypatch, second,
                                                                                        stable, kept, maps):
    """IPOPT stopped short of convergence (the stall stop): one restart from the simulated design, kept
    only if it is cheaper and stable; the iterations and seconds are those of both solves; only the
    designs that may be kept have their Poincare map linearized."""
    from types import SimpleNamespace

    from hzd_cli.errors import InfeasibleError
    from hzd_cli.stages import optimize_collocation as stage

    starts, linearized = [], []

    def simulated(config, system, reference, settings, options, guess, same_cost=True, stall_iterations=40,
                  back_off=True):
        starts.append((guess, same_cost, back_off))
        if len(starts) == 2 and second is None:
            raise InfeasibleError("the restart's design failed its check", domain="pre_impact")
        cost = 5.0 if len(starts) == 1 else second
        return SimpleNamespace(cost=cost, status="stopped: no cheaper near-feasible point", converged=False,
                               iterations=100, seconds=10.0, gait=None, x_minus=None), f"check {len(starts)}", settings

    def with_stability(config, system, design, check, settings):
        if not isinstance(check, str):       # linearized already (the real one returns it as it is)
            return check
        linearized.append(check)
        return SimpleNamespace(passed=stable or check == "check 1", reason=lambda: "unstable", name=check)

    monkeypatch.setattr(stage, "_simulated", simulated)
    monkeypatch.setattr(stage, "_with_stability", with_stability)
    monkeypatch.setattr(stage, "sampled_step", lambda *args: "the design's step")
    design, check = stage._checked(None, None, None, None, None, None)
    assert starts == [(None, True, True), ("the design's step", False, False)] and design.cost == kept   # no back-off
    assert (design.iterations, design.seconds, "restarted from its design of cost 5.0000" in design.status) == \
        ((200, 20.0, True) if kept == 4.0 else (100, 10.0, False))
    assert check.name == ("check 2" if kept == 4.0 else "check 1")
    assert linearized == maps


@pytest.mark.parametrize("converged, guess, same_cost", [
    (True, None, True),                  # IPOPT met its optimality test
    (False, "a design's step", True),    # a warm start of this problem (--start, the robot YAML's design)
])
def test_a_converged_solve_or_a_warm_start_is_not_restarted(monkeypatch, converged, guess, same_cost):
    from types import SimpleNamespace

    from hzd_cli.stages import optimize_collocation as stage

    from hzd_cli.model.optimization.near_feasible import POLISH_STALL_ITERATIONS, STALL_ITERATIONS

    calls = []
    design = SimpleNamespace(cost=5.0, status="Solve_Succeeded" if converged else "stopped", converged=converged,
                             iterations=80, seconds=8.0)
    stable = SimpleNamespace(passed=True)
    monkeypatch.setattr(stage, "_simulated", lambda *args: calls.append(args[-1]) or (design, "check", None))
    monkeypatch.setattr(stage, "_with_stability", lambda config, system, d, check, settings: stable)
    assert stage._checked(None, None, None, None, None, guess, same_cost) == (design, stable)
    assert calls == [STALL_ITERATIONS if guess is None else POLISH_STALL_ITERATIONS]   # a warm start is polished


def test_an_unstable_design_is_refused_naming_its_eigenvalue(monkeypatch):
    """The design that is kept is linearized, and an unstable one is refused with its largest |lambda|."""
    from types import SimpleNamespace

    from hzd_cli.errors import InfeasibleError
    from hzd_cli.stages import optimize_collocation as stage

    design = SimpleNamespace(cost=5.0, status="Solve_Succeeded", converged=True)
    unstable = SimpleNamespace(passed=False, failure=None, state_difference=1e-4, max_eigenvalue=1.2,
                               reason=lambda: "the gait is unstable: largest Poincare eigenvalue magnitude 1.2000")
    system = SimpleNamespace(domains=[SimpleNamespace(name="pre_impact")])
    monkeypatch.setattr(stage, "_simulated", lambda *args, **kwargs: (design, "check", None))
    monkeypatch.setattr(stage, "_with_stability", lambda *args: unstable)
    with pytest.raises(InfeasibleError, match="unstable: largest Poincare eigenvalue magnitude 1.2") as error:
        stage._checked(None, system, None, None, None, None)
    assert error.value.domain == "pre_impact"


@pytest.mark.parametrize("reason, again_passes, back_off, searches", [
    ("friction", True, True, 2),     # backed off: the polished design passes and is kept, with its settings
    ("impulse", False, True, 2),     # backed off, and the polished design fails too: refused
    ("scuff", None, True, 1),        # no margin to widen: refused without another search
    ("friction", None, False, 1),    # a restart: refused without another search
])
def test_a_design_that_breaks_a_margin_in_simulation_is_polished_once_with_that_margin_widened(
        monkeypatch, reason, again_passes, back_off, searches):
    """The rows hold at the mesh's points, the simulation checks between them: where it breaks a row
    family with a margin, one polish from the design's simulated step with that margin widened."""
    from types import SimpleNamespace

    from hzd_cli.errors import InfeasibleError, SimulationError
    from hzd_cli.model.optimization.near_feasible import POLISH_STALL_ITERATIONS, STALL_ITERATIONS
    from hzd_cli.stages import optimize_collocation as stage

    settings, calls = TranscriptionSettings(epsilon=10.0), []

    def refined(config, system, reference, used, options, guess, same_cost, stall_iterations):
        calls.append((used, guess, same_cost, stall_iterations))
        passes = len(calls) == 2 and again_passes
        failure = None if passes else SimulationError(f"search {len(calls)} breaks its {reason} row", step=0,
                                                      time=0.1, domain="intermediate", reason=reason)
        check = DesignCheck(1e-4, 1e-5, 3 if passes else 0, failure, None, None)
        return SimpleNamespace(cost=5.0, status="stopped", gait="gait", x_minus="x-", iterations=100,
                               seconds=10.0), check, None

    monkeypatch.setattr(stage, "_refined", refined)
    monkeypatch.setattr(stage, "sampled_step", lambda system, gait, x_minus, used: ("sampled", gait, x_minus, used))
    system = SimpleNamespace(domains=[SimpleNamespace(name="pre_impact")])
    if again_passes:
        design, check, used = stage._simulated(None, system, None, settings, None, None)
        assert check.simulated and used == settings.backed_off(reason) and used.friction_margin == 0.03
        assert design.status == "stopped; designed again with the margin of friction widened"
        assert (design.iterations, design.seconds) == (200, 20.0)          # both searches'
    else:
        with pytest.raises(InfeasibleError, match=f"search {searches} breaks its {reason} row") as error:
            stage._simulated(None, system, None, settings, None, None, back_off=back_off)
        assert error.value.domain == "intermediate"
    assert len(calls) == searches and calls[0] == (settings, None, True, STALL_ITERATIONS)
    if searches == 2:
        assert calls[1] == (settings.backed_off(reason), ("sampled", "gait", "x-", settings), True,
                            POLISH_STALL_ITERATIONS)
