"""The search for a gait: a reference, a start and IPOPT on the transcribed step.

From a warm start (a gait and its state on the last guard, e.g. a robot's shipped solution)
the closed loop's simulated step sampled on the mesh; from nothing, the reference's
reconstruction of the step (e.g. the walking functions of the human fit). One solve by IPOPT;
a start that meets most rows already (a warm one) is solved with IPOPT's warm-start settings.
"""

from __future__ import annotations

import logging
from dataclasses import replace

from hzd_cli.errors import InfeasibleError
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.initial_guess import Guess
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.gait_design import GaitDesign, design
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.references.reference import Reference

log = logging.getLogger(__name__)

#: IPOPT from a nearly feasible start: a small barrier parameter and bounds pushed in little, so
#: that the first iterations do not move the start away from the constraints it meets (IPOPT's
#: warm-start advice, Wachter and Biegler 2006 Sect. 3.6).
WARM_START = {"mu_init": 1e-6, "bound_push": 1e-8, "bound_frac": 1e-8, "slack_bound_push": 1e-8,
              "slack_bound_frac": 1e-8}


def search_gait(system: HybridSystem, reference: Reference, settings: TranscriptionSettings, options: IpoptOptions,
                start: Guess | None = None) -> GaitDesign:
    """The gait closest to the reference that meets every constraint (module docstring).

    Args:
        system: The domain cycle.
        reference: What the gait is fitted to (its cost, template and start from nothing).
        settings: The problem's constants and mesh.
        options: IPOPT's options.
        start: A warm start sampled on the mesh, or None to start from the reference.

    Raises:
        InfeasibleError: The solve ended with a constraint violated, naming the worst families.
    """
    template = reference.template(system)
    guess = start if start is not None else reference.scratch(system, template, settings.fractions_of(system))
    transcription = GaitTranscription(system, template, settings, reference.cost, guess)
    log.info("%s intervals, %d variables, %d constraints, %d Jacobian nonzeros",
             ",".join(map(str, settings.intervals_of(len(system)))), transcription.n, transcription.m,
             transcription.assembly.rows.size)
    warm = replace(options, extra={**WARM_START, **options.extra}) if start is not None else options
    result = design(transcription, warm, reference.cost_label)
    if not result.feasible:
        listing = "; ".join(f"{name} (by {value:.3g})" for name, value in result.worst(4))
        raise InfeasibleError(f"the gait problem was not solved ({result.status} after {result.iterations} "
                              f"iterations); violated: {listing}", domain=_domain_of(result, system),
                              residuals=dict(result.worst(len(result.violations))),
                              hint="start from another gait (--start), change the mesh (--intervals) or "
                                   "loosen a bound")
    return result


def _domain_of(result: GaitDesign, system: HybridSystem) -> str:
    """The domain named by the most violated constraint family (the last domain if none is)."""
    worst = result.worst(1)
    names = [d.name for d in system.domains]
    return next((n for n in names if worst and worst[0][0].endswith(f" {n}")), names[-1])
