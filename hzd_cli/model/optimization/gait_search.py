"""The search for a gait: a reference, a start and IPOPT on the transcribed step.

From a warm start (a gait and its state on the last guard, e.g. a robot's shipped solution)
the closed loop's simulated step sampled on the mesh; from nothing, the reference's
reconstruction of the step (e.g. the walking functions of the human fit). One solve by IPOPT;
a start that meets most rows already (a warm one) is solved with IPOPT's warm-start settings.
"""

from __future__ import annotations

import logging
import time
from dataclasses import replace

from hzd_cli.errors import InfeasibleError, SimulationError
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.initial_guess import Guess, from_closed_loop
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.constraint_projection import project
from hzd_cli.model.optimization.gait_design import GaitDesign, design, read_design
from hzd_cli.model.optimization.ipopt_solver import WARM_START, IpoptOptions
from hzd_cli.model.optimization.near_feasible import STALL_ITERATIONS
from hzd_cli.model.optimization.references.reference import Reference
from hzd_cli.model.simulation.closed_loop import ClosedLoop

log = logging.getLogger(__name__)

#: IPOPT's iterations on the finer mesh where Newton's projection fails (refine): enough to bridge a
#: coarse mesh's error, while a finer mesh's iteration costs twice a coarse one's (docs/collocation.md).
REFINE_ITERATIONS = 200
#: IPOPT's WARM_START for a start that meets the rows but minimizes another cost (another subject's design):
#: a barrier parameter of 1e-3 leaves the iterates room to leave the start's active bounds.
OTHER_COST_START = {**WARM_START, "mu_init": 1e-3}


def search_gait(system: HybridSystem, reference: Reference, settings: TranscriptionSettings, options: IpoptOptions,
                start: Guess | None = None, same_cost: bool = True,
                stall_iterations: int = STALL_ITERATIONS) -> GaitDesign:
    """The gait closest to the reference that meets every constraint (module docstring).

    Args:
        system: The domain cycle.
        reference: What the gait is fitted to (its cost, template and start from nothing).
        settings: The problem's constants and mesh.
        options: IPOPT's options.
        start: A warm start sampled on the mesh, or None to start from the reference's reconstruction.
        same_cost: Whether the start minimizes this reference's cost (WARM_START) or another's
            (OTHER_COST_START).
        stall_iterations: Iterations without a cheaper near-feasible point after which IPOPT is stopped
            (:mod:`near_feasible`).

    Raises:
        InfeasibleError: The solve ended with a constraint violated, naming the worst families.
    """
    template = reference.template(system)
    guess = start if start is not None else reference.scratch(system, template, settings.fractions_of(system))
    transcription = GaitTranscription(system, template, settings, reference.cost, guess)
    return _solved(transcription, reference, options, start is not None, same_cost, stall_iterations)


def _solved(transcription: GaitTranscription, reference: Reference, options: IpoptOptions, warm_start: bool,
            same_cost: bool = True, stall_iterations: int = STALL_ITERATIONS) -> GaitDesign:
    """:func:`search_gait` on its transcription (from its start, a warm start if ``warm_start``)."""
    system, settings = transcription.system, transcription.settings
    log.info("%s intervals, %d variables, %d constraints, %d Jacobian nonzeros",
             ",".join(map(str, settings.intervals_of(len(system)))), transcription.n, transcription.m,
             transcription.assembly.rows.size)
    barrier = WARM_START if same_cost else OTHER_COST_START
    warm = replace(options, extra={**barrier, **options.extra}) if warm_start else options
    result = design(transcription, warm, reference.cost_label, stall_iterations)
    if not result.feasible:
        listing = "; ".join(f"{name} (by {value:.3g})" for name, value in result.worst(4))
        raise InfeasibleError(f"the gait problem was not solved ({result.status} after {result.iterations} "
                              f"iterations); violated: {listing}", domain=_domain_of(result, system),
                              residuals=dict(result.worst(len(result.violations))),
                              hint="start from another gait (--start), change the mesh (--intervals) or "
                                   "loosen a bound")
    return result


def sampled_step(system: HybridSystem, gait, x_minus, settings: TranscriptionSettings) -> Guess:
    """A gait's closed-loop step (gain settings.epsilon) from x_minus, sampled on the settings' mesh: a warm start."""
    loop = ClosedLoop(system, system.gait_for(gait), settings.epsilon)
    return from_closed_loop(loop, x_minus, settings.fractions_of(system))


def refine(system: HybridSystem, reference: Reference, settings: TranscriptionSettings,
           coarse: GaitDesign, options: IpoptOptions | None) -> tuple[GaitDesign, TranscriptionSettings]:
    """The design on a mesh of twice the intervals, and that mesh's settings.

    The closed loop of the coarse design's gait, simulated from its state on the last guard and
    sampled on the finer mesh, meets the finer rows up to the coarse mesh's error in the
    periodicity and the entries (the defects hold to the integrator's tolerance); Newton's
    projection onto the rows removes it, moving the gait as little as it can. The cost is not
    minimized again: the coarse mesh's minimizer moved by its discretization error. Where that error
    is too large for Newton's projection, IPOPT (``options``, at most REFINE_ITERATIONS iterations;
    None: not tried) solves the finer mesh's problem from the sampled step.

    Raises:
        InfeasibleError: The closed loop did not finish its step, or neither the projection nor IPOPT
            met every row.
    """
    start = time.perf_counter()
    finer = replace(settings, intervals=tuple(2 * k for k in settings.intervals_of(len(system))))
    mesh = ",".join(map(str, finer.intervals))
    try:
        guess = sampled_step(system, coarse.gait, coarse.x_minus, finer)
    except SimulationError as error:     # a design that failed its check need not finish its step
        raise InfeasibleError(f"the design's closed loop did not finish a step to refine onto {mesh} intervals: "
                              f"{error}", domain=error.domain,
                              hint="start from another gait (--start) or refine the mesh (--intervals)") from error
    transcription = GaitTranscription(system, reference.template(system), finer, reference.cost, guess)
    projection = project(transcription, transcription.x0)
    log.info("refined onto %s intervals: %d Newton steps, violation %.1e", mesh, projection.steps,
             projection.max_violation)
    result = read_design(transcription, transcription.physical(projection.x), reference.cost_label,
                         f"{coarse.status}; refined onto {mesh} intervals", coarse.iterations,
                         coarse.seconds + time.perf_counter() - start)
    if not result.feasible and options is not None:
        result = _solved_on(transcription, reference, options, coarse, result.max_violation)
        result.seconds = coarse.seconds + time.perf_counter() - start
    if not result.feasible:
        listing = "; ".join(f"{name} (by {value:.3g})" for name, value in result.worst(4))
        raise InfeasibleError(f"the gait did not survive the refinement onto {mesh} intervals; violated: {listing}",
                              domain=_domain_of(result, system), residuals=dict(result.worst(len(result.violations))),
                              hint="give a finer mesh (--intervals)")
    return result, finer


def _solved_on(finer: GaitTranscription, reference: Reference, options: IpoptOptions, coarse: GaitDesign,
               left: float) -> GaitDesign:
    """IPOPT on the finer mesh's transcription (the projection's, from the coarse design's sampled step),
    where the projection left ``left``."""
    mesh = ",".join(map(str, finer.settings.intervals))
    log.info("the projection onto %s intervals left %.1e: solving there from the simulated step", mesh, left)
    capped = replace(options, max_iter=min(options.max_iter, REFINE_ITERATIONS))
    try:
        result = _solved(finer, reference, capped, warm_start=True)
    except InfeasibleError as error:
        raise InfeasibleError(f"the gait did not survive the refinement onto {mesh} intervals: {error.detail}",
                              domain=error.domain, residuals=error.residuals,
                              hint="give a finer mesh (--intervals)") from error
    result.status = f"{coarse.status}; solved again on {mesh} intervals from its simulated step ({result.status})"
    result.iterations += coarse.iterations
    return result


def _domain_of(result: GaitDesign, system: HybridSystem) -> str:
    """The domain named by the most violated constraint family (the last domain if none is)."""
    worst = result.worst(1)
    names = [d.name for d in system.domains]
    return next((n for n in names if worst and worst[0][0].endswith(f" {n}")), names[-1])
