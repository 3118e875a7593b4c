"""The reference subject's design as a start: BackgroundSearch forks its search and returns its design
or its error; search_gait starts IPOPT from it with the barrier of a start from another cost."""

from __future__ import annotations

import multiprocessing
import os
from dataclasses import replace

import numpy as np
import pytest

from hzd_cli.errors import InfeasibleError
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization import background_search, gait_search
from hzd_cli.model.optimization.background_search import BackgroundSearch
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.outputs.definitions import parse_output_selection
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def kneed_problem() -> tuple[HybridSystem, HumanReference, TranscriptionSettings]:
    """The under-actuated kneed biped of subject 1 on 4 intervals (Ames 2011's rows: no friction cone
    or torque bound), a problem IPOPT solves from the fit in about a second."""
    robot = RobotChoice.resolve("kneed_biped", SUBJECT, None, "ames").build()
    reference = HumanReference.of(read_subject_csv(SUBJECT), parse_output_selection("Y1"), "cwf", robot)
    settings = TranscriptionSettings(epsilon=20.0, friction=False, torque_scale=None, force_margin=0.0,
                                     max_duration=0.8, intervals=(4,), max_step_time=reference.data.duration)
    return HybridSystem(robot, "under"), reference, settings


def test_the_forked_search_is_the_search_in_this_process_and_its_error_comes_back_as_raised() -> None:
    system, reference, settings = kneed_problem()
    options = IpoptOptions(tol=1e-6, limited_memory_max_history=20, progress_every=0)
    with BackgroundSearch(system, reference, settings, options, parallel=False) as here:
        mine = here.result()
    before = set(multiprocessing.active_children())         # other tests' processes, if any, are not ours
    with BackgroundSearch(system, reference, settings, options, parallel=True) as forked:
        started = set(multiprocessing.active_children()) - before
        assert len(started) == 1
        theirs = forked.result()
    assert not any(process.is_alive() for process in started)
    assert mine.feasible and theirs.cost == mine.cost and theirs.iterations == mine.iterations
    np.testing.assert_array_equal(theirs.solution, mine.solution)

    with BackgroundSearch(system, reference, settings, replace(options, max_iter=1), parallel=True) as failing:
        with pytest.raises(InfeasibleError, match="was not solved") as raised:
            failing.result()
    assert raised.value.domain == "single_support" and raised.value.residuals


def test_a_search_process_that_dies_is_one_error_with_its_exit_code(monkeypatch) -> None:
    """A forked search that ends without an answer (killed, out of memory) is an error, not a wait."""
    monkeypatch.setattr(background_search, "search_gait", lambda *args: os._exit(3))
    with BackgroundSearch(None, None, None, IpoptOptions(), parallel=True) as dying:
        with pytest.raises(InfeasibleError, match="exit code 3"):
            dying.result()


def test_a_start_from_another_cost_starts_ipopts_barrier_at_1e_3(monkeypatch) -> None:
    """The reference subject's design meets the rows but minimizes another cost: IPOPT starts from it
    with a barrier of 1e-3 (OTHER_COST_START), a start of this cost's problem with 1e-6 (WARM_START)."""
    system, reference, settings = kneed_problem()
    start = reference.scratch(system, reference.template(system), settings.fractions_of(system))
    barriers = []

    def solved(transcription, options, label, stall_iterations):
        barriers.append(options.extra["mu_init"])
        raise InfeasibleError("recorded")

    monkeypatch.setattr(gait_search, "design", solved)
    for same_cost in (True, False):
        with pytest.raises(InfeasibleError, match="recorded"):
            gait_search.search_gait(system, reference, settings, IpoptOptions(), start, same_cost)
    assert barriers == [gait_search.WARM_START["mu_init"], gait_search.OTHER_COST_START["mu_init"]] == [1e-6, 1e-3]


def test_any_error_of_the_forked_search_comes_back_as_raised(monkeypatch) -> None:
    """Not only InfeasibleError: the forked search raises what the search in this process would."""
    from hzd_cli.errors import SimulationError

    def failing(*args):
        raise SimulationError("the sampled step fell", step=0, time=0.25, domain="single_support", reason="fall")

    monkeypatch.setattr(background_search, "search_gait", failing)
    with BackgroundSearch(None, None, None, IpoptOptions(), parallel=True) as forked:
        with pytest.raises(SimulationError, match="the sampled step fell") as raised:
            forked.result()
    assert (raised.value.step, raised.value.domain, raised.value.reason) == (0, "single_support", "fall")
