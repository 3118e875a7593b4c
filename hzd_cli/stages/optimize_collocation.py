"""``hzd optimize --method collocation``: a gait of any cycle by direct collocation (Hereid et al. 2018).

The human reference (Zhao (57), Ames (11)) of the subject, the cycle's outputs (``--outputs``
on a single domain, the robot YAML's per domain otherwise) with CWFs on a single domain and
ECWFs (Zhao (26)) on several; one Hermite-Simpson transcription of the step, solved by IPOPT
from ``--start`` or the robot YAML's ``design:`` (simulated and sampled on the mesh), else from the fit.
The design is kept only if the product's simulator walks it, its simulated step is the
designed one, and its Poincare map is stable (:mod:`hzd_cli.model.optimization.design_check`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import h5py
import yaml

from hzd_cli.errors import ConfigError, InfeasibleError, SimulationError
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.io.path_checks import same_file
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.background_search import BackgroundSearch
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.design_check import CHECK_STEPS, DesignCheck, simulate_design, with_stability
from hzd_cli.model.optimization.gait_design import GaitDesign
from hzd_cli.model.optimization.gait_search import refine, sampled_step, search_gait
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.near_feasible import POLISH_STALL_ITERATIONS, STALL_ITERATIONS
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import why_not_closed_form
from hzd_cli.stages.optimize_inputs import require_outputs, shipped_design, warm_start
from hzd_cli.stages.multi_domain_result import (
    correlation_lines,
    correlations_of,
    declared_outputs,
    write_human_outputs,
)
from hzd_cli.stages.output_selection import selected_outputs

log = logging.getLogger(__name__)

#: IPOPT iterations when ``--max-iterations`` is not given.
ITERATIONS = 500
#: Longest domain, in human step durations: the cost (in tau) does not see time, and without
#: this bound the under-actuated kneed biped's design slows to the 2 s default (docs/collocation.md).
DURATION_BOUND = 1.5
#: Doublings of the mesh tried while the design fails its check (gait_search.refine).
REFINEMENTS = 2
#: Solves restarted from a design whose solve IPOPT stopped short of convergence (_checked).
RESTARTS = 1


@dataclass
class CollocationOptimizeResult:
    """A designed gait that passed its check, with what the solver and the check reported."""

    spec: GaitSpec
    design: GaitDesign
    check: DesignCheck
    reference: HumanReference
    correlations: dict[str, float]
    coordinates: list[str]
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        d, c = self.design, self.check
        return {"stage": "optimize-phzd", "method": "collocation", "subject": self.reference.subject.name,
                "robot": self.spec.robot.robot, "actuation": self.spec.actuation, "cost": d.cost,
                "success": True, "status": d.status, "iterations": d.iterations, "seconds": d.seconds,
                "size": dict(zip(("variables", "constraints", "jacobian_nonzeros"), d.size)),
                "max_violation": d.max_violation, "durations": [s.duration for s in d.steps],
                "step_difference": c.state_difference, "time_difference": c.time_difference,
                "max_eigenvalue": c.max_eigenvalue, "correlations": self.correlations,
                "v_hip": self.spec.gait.v_hip, "gait": self.spec.gait.to_dict(),
                "fixed_point": d.x_minus.tolist(), "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        d, c = self.design, self.check
        n, m, nnz = d.size
        lines = [f"{self.reference.subject.name}: collocation of '{self.spec.actuation}' on '{self.spec.robot.robot}', "
                 f"{d.cost_label} {d.cost:.4f}; IPOPT {d.status} after {d.iterations} iterations, {d.seconds:.1f} s",
                 f"NLP: {n} variables, {m} constraints, {nnz} Jacobian nonzeros; largest violation {d.max_violation:.2e}",
                 "domains: " + ", ".join(f"{s.name} {s.duration:.4f} s" for s in d.steps),
                 f"check: simulated minus designed step {c.state_difference:.2e} (state), {c.time_difference:.2e} s; "
                 f"{c.simulated_steps} steps admissible; largest |lambda| {c.max_eigenvalue:.4f}"]
        lines += correlation_lines(self.correlations)
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        d, c = self.design, self.check
        with write_artifact(path, "optimize", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(self.spec.to_dict(), sort_keys=False)
            h5.attrs.update({"combination": "collocation", "subject": self.reference.subject.name, "cost": d.cost,
                             "success": True, "message": d.status, "seconds": d.seconds,
                             "iterations": d.iterations, "multi_domain": len(d.steps) > 1,
                             "step_difference": c.state_difference, "max_eigenvalue": c.max_eigenvalue})
            h5.create_group("constraints/violations").attrs.update(d.violations)
            h5.create_dataset("fixed_point/x_minus", data=d.x_minus)
            h5["fixed_point"].create_dataset("coordinates", data=self.coordinates, dtype=h5py.string_dtype())
            for s in d.steps:
                g = h5.create_group(f"design/{s.name}")
                g.attrs["duration"] = s.duration
                g.create_dataset("t", data=s.t)
                g.create_dataset("x", data=s.x)
                g.create_dataset("u", data=s.u)
            write_human_outputs(h5, self.reference.data, self.correlations)


def intervals_of(text: str | None, system: HybridSystem) -> tuple[int, ...]:
    """``--intervals``: one count for every domain or one per domain ("6,10,8"); () for the default."""
    if text is None:
        return ()
    try:
        counts = tuple(int(k) for k in str(text).split(","))
    except ValueError:
        raise ConfigError(f"{text!r} is not a list of whole numbers", key="intervals", hint="e.g. 12 or 6,10,8") from None
    if len(counts) == 1:
        counts = counts * len(system)
    if len(counts) != len(system) or min(counts) < 2 or max(counts) > 200:
        raise ConfigError(f"{text!r}: give one count for every domain or one per domain ({len(system)}), each 2-200",
                          key="intervals")
    return counts


def reference_of(config, system: HybridSystem) -> HumanReference:
    """The subject's human reference with the cycle's outputs (module docstring)."""
    subject = read_subject_csv(config.subject)
    if len(system) == 1 and not system.domains[0].spec.outputs:
        names = selected_outputs(config.outputs)
        require_outputs(system, names)
        return HumanReference.of(subject, names, "cwf", system.robot)
    return HumanReference.of(subject, declared_outputs(config, system), "ecwf", system.robot)


def settings_of(config, system: HybridSystem, reference: HumanReference) -> TranscriptionSettings:
    """The transcription's constants from the options and the human step's duration."""
    human = reference.data.duration
    settings = TranscriptionSettings(
        epsilon=config.epsilon, intervals=intervals_of(config.intervals, system), sigma=config.sigma,
        h_max=config.h_max, min_step_length=config.min_step_length if len(system) > 1 else 0.0,
        max_step_time=config.max_step_time or (human if len(system) == 1 else 2.0 * human),
        max_duration=DURATION_BOUND * human, strike_speed=config.strike_speed, max_eigenvalue=config.max_eigenvalue)
    if settings.strike_speed is not None and settings.strike_speed <= settings.transversality:
        raise ConfigError(f"{settings.strike_speed:g} m/s leaves no strike: the guard must be crossed downward at "
                          f"more than {settings.transversality:g} m/s (transversality)", key="strike_speed")
    reason = why_not_closed_form(system)
    if settings.max_eigenvalue is not None and reason is not None:
        raise ConfigError(f"max_eigenvalue bounds the closed-form restricted Poincare map, and robot "
                          f"'{system.robot.name}' ({system.variant}) has none: {reason}", key="max_eigenvalue")
    return settings


def _checked(config, system: HybridSystem, reference: HumanReference, settings: TranscriptionSettings,
             options: IpoptOptions, guess, same_cost: bool = True) -> tuple[GaitDesign, DesignCheck]:
    """A design that passed its check: simulated (:func:`_simulated`), restarted from itself while IPOPT
    stopped short of convergence (at most RESTARTS times) and kept only where the restart lowers the cost
    and is stable, then stable itself (:func:`_stable`). A warm start of this problem (``guess`` with
    ``same_cost``) is a design already: its solve is a polish, stopped after POLISH_STALL_ITERATIONS
    without a cheaper point, and not restarted. Only the kept design's Poincare map is linearized, the
    check's costly part.

    IPOPT's limited-memory Hessian stalls on the way from a rough start (docs/collocation.md); a
    solve from the projected, checked design starts near the rows with a fresh Hessian model, its
    barrier at 1e-3 (``same_cost=False``): the design meets the rows but is no minimizer."""
    polish = guess is not None and same_cost
    design, check, settings = _simulated(config, system, reference, settings, options, guess, same_cost,
                                         POLISH_STALL_ITERATIONS if polish else STALL_ITERATIONS)
    restarts = 0 if polish else RESTARTS
    for _ in range(restarts):
        if design.converged:
            break
        log.info("IPOPT stopped short (%s, cost %.4f): restarting from the design", design.status, design.cost)
        try:
            start = sampled_step(system, design.gait, design.x_minus, settings)
            again, again_check, _ = _simulated(config, system, reference, settings, options, start, same_cost=False,
                                               back_off=False)
        except (InfeasibleError, SimulationError) as error:
            log.info("the restart was refused (%s); keeping the design", error)
            break
        if again.cost >= design.cost:
            break
        again_check = _with_stability(config, system, again, again_check, settings)
        if not again_check.passed:
            log.info("the restart's design failed its check (%s); keeping the design", again_check.reason())
            break
        design, check = _following(again, design, f"restarted from its design of cost {design.cost:.4f}"), again_check
    return _stable(config, system, design, check, settings)


def _simulated(config, system: HybridSystem, reference: HumanReference, settings: TranscriptionSettings,
               options: IpoptOptions, guess, same_cost: bool = True, stall_iterations: int = STALL_ITERATIONS,
               back_off: bool = True) -> tuple[GaitDesign, DesignCheck, TranscriptionSettings]:
    """A design whose simulated steps are admissible and the designed ones (:func:`_refined`), and the
    settings it was found with; else InfeasibleError. Where the simulation broke a row family that has a
    margin (a friction cone, a normal force or impulse, the trailing foot's lift-off: the design meets
    it at the mesh's points, the simulation between them too), the design is polished once from its
    simulated step with that margin widened (``TranscriptionSettings.backed_off``), unless ``back_off`` is
    False (a restart, which has a design to fall back on: the polish rarely beats it)."""
    design, check, error = _refined(config, system, reference, settings, options, guess, same_cost,
                                    stall_iterations)
    failed = back_off and not check.simulated and check.failure is not None
    wider = settings.backed_off(check.failure.reason) if failed else None
    if wider is not None:
        log.info("%s: designing again with a wider margin on that row", check.reason())
        try:
            start = sampled_step(system, design.gait, design.x_minus, settings)
            again, again_check, again_error = _refined(config, system, reference, wider, options, start, True,
                                                       POLISH_STALL_ITERATIONS)
        except (InfeasibleError, SimulationError) as failure:
            log.info("the design with the wider margin was refused (%s)", failure)
        else:
            again = _following(again, design, f"designed again with the margin of {check.failure.reason} widened")
            if again_check.simulated:
                return again, again_check, wider
            design, check, error = again, again_check, again_error
    if error is not None:
        raise error
    if not check.simulated:
        raise _refusal(system, design, check)
    return design, check, settings


def _following(later: GaitDesign, earlier: GaitDesign, how: str) -> GaitDesign:
    """``later``, a design solved from ``earlier``'s step, with ``how`` in its status and the iterations
    and seconds of both solves."""
    later.status = f"{later.status}; {how}"
    later.iterations += earlier.iterations
    later.seconds += earlier.seconds
    return later


def _refined(config, system: HybridSystem, reference: HumanReference, settings: TranscriptionSettings,
             options: IpoptOptions, guess, same_cost: bool, stall_iterations: int
             ) -> tuple[GaitDesign, DesignCheck, InfeasibleError | None]:
    """The design of one search, its simulated check, and why the mesh's refinement failed (or None).
    While the simulated steps are not the admissible designed ones, the mesh is refined: the simulated
    orbit differs from the design by the mesh's error, and a design whose margins (a normal force, the
    friction reserve, the step's end) that error uses up passes on a finer mesh. An unstable orbit is no
    mesh error, so stability is left to :func:`_stable`. IPOPT finishes a failed projection on the first
    finer mesh only: on the second, its iterations cost four times the coarse mesh's
    (docs/collocation.md). ``stall_iterations``: IPOPT's stop (near_feasible)."""
    design = search_gait(system, reference, settings, options, guess, same_cost, stall_iterations)
    check = simulate_design(ClosedLoop(system, design.gait, config.epsilon), design, CHECK_STEPS, settings.friction)
    for refinement in range(REFINEMENTS):
        if check.simulated:
            break
        log.info("%s: refining the mesh", check.reason())
        try:
            design, settings = refine(system, reference, settings, design, options if refinement == 0 else None)
        except InfeasibleError as error:
            return design, check, error
        check = simulate_design(ClosedLoop(system, design.gait, config.epsilon), design, CHECK_STEPS,
                                settings.friction)
    return design, check, None


def _with_stability(config, system: HybridSystem, design: GaitDesign, check: DesignCheck,
                    settings: TranscriptionSettings) -> DesignCheck:
    """``check`` with the design's Poincare map linearized (once)."""
    if check.linearized:
        return check
    return with_stability(ClosedLoop(system, design.gait, config.epsilon), design.x_minus, check,
                          settings.friction)


def _stable(config, system: HybridSystem, design: GaitDesign, check: DesignCheck,
            settings: TranscriptionSettings) -> tuple[GaitDesign, DesignCheck]:
    """The simulated design with its stability, else InfeasibleError (unstable, or no fixed point)."""
    check = _with_stability(config, system, design, check, settings)
    if not check.passed:
        raise _refusal(system, design, check)
    return design, check


def _refusal(system: HybridSystem, design: GaitDesign, check: DesignCheck) -> InfeasibleError:
    """The error of a design that failed its check, naming the domain and the check's part."""
    domain = system.domains[-1].name if check.failure is None else check.failure.domain
    return InfeasibleError(f"the designed gait (cost {design.cost:.4f}, {design.status}) failed its check: "
                           f"{check.reason()}", domain=domain,
                           residuals={"step_difference": check.state_difference,
                                      "max_eigenvalue": check.max_eigenvalue},
                           hint="refine the mesh (--intervals), or start from another gait (--start)")


def _designed(config, system: HybridSystem, reference: HumanReference, settings: TranscriptionSettings,
              options: IpoptOptions) -> tuple[GaitDesign, DesignCheck]:
    """The checked design from ``--start``; else from the subject's fit; else, if the robot YAML
    names another reference subject (``subject:``), from that subject's design from its own fit (its
    own problem, step-time bounds included), a warm start for this subject's cost (the rows do not
    depend on the subject, and from some subjects' fits IPOPT finds no point that meets them:
    docs/collocation.md). With ``workers`` > 1 the reference subject's design runs in a second
    process while this one tries the subject's fit, so that a failed fit costs no wall time. The robot
    YAML's ``start:`` is not a start here: it is the gait the simulation-based method (SLIP) begins
    from, and need not be near a solution of this transcription (AMBER2's shipped HIO gait is not:
    docs/limits.md). Its ``design:`` (a design of the reference subject) is, unless ``--from-scratch``,
    that subject's first start: from it the solve is well-conditioned, where the design from a fit depends
    on the start's last bits (docs/collocation.md); if the design from it fails, the fit is tried. Other
    subjects do not start from it: from their own fits they come out cheaper (docs/collocation.md)."""
    warm = warm_start(config, system, shipped=False)
    if warm is not None:
        guess = sampled_step(system, warm.gait, warm.initial_state, settings)
        return _checked(config, system, reference, settings, options, guess)
    from_design = _from_robot_design(config, system, reference, settings, options)
    if from_design is not None:
        return from_design
    other = system.robot.description.subject
    if other is None or same_file(Path(other), Path(config.subject)):
        return _checked(config, system, reference, settings, options, None)
    base_config = replace(config, subject=other)
    base_reference = reference_of(base_config, system)
    base_settings = settings_of(base_config, system, base_reference)
    with BackgroundSearch(system, base_reference, base_settings, options, parallel=config.workers > 1) as base:
        try:
            return _checked(config, system, reference, settings, options, None)
        except InfeasibleError as error:
            log.warning("from the fit of %s: %s; designing the robot's reference subject %s from its fit, then "
                        "%s from that design", reference.subject.name, error, other, reference.subject.name)
            base_design = base.result()
            guess = sampled_step(system, base_design.gait, base_design.x_minus, settings)
    return _checked(config, system, reference, settings, options, guess, same_cost=False)


def _from_robot_design(config, system: HybridSystem, reference: HumanReference, settings: TranscriptionSettings,
                       options: IpoptOptions) -> tuple[GaitDesign, DesignCheck] | None:
    """The checked design of the reference subject from the robot YAML's ``design:``; None for another
    subject, where there is none or it is not to be used, or where the design from it fails."""
    design = shipped_design(config, system)
    subject = system.robot.description.subject
    if design is None or subject is None or not same_file(Path(config.subject), subject):
        return None
    log.warning("hzd optimize: starting from the robot YAML's design %s (--from-scratch: from the human fit)",
                system.robot.description.design)
    guess = sampled_step(system, design.gait, design.initial_state, settings)
    try:
        return _checked(config, system, reference, settings, options, guess)
    except InfeasibleError as error:
        log.warning("from the robot YAML's design: %s; designing from the human fit", error)
        return None


def run_collocation(config, choice: RobotChoice, system: HybridSystem) -> CollocationOptimizeResult:
    """Design the gait, check it by simulation and the Poincare map, and write it (nothing if it fails)."""
    if config.max_iterations is not None and config.max_iterations < 1:
        raise ConfigError(f"must be at least 1 for collocation, not {config.max_iterations}: with no IPOPT "
                          "iteration the start is not a design", key="max_iterations")
    reference = reference_of(config, system)
    settings = settings_of(config, system, reference)
    options = IpoptOptions(max_iter=config.max_iterations or ITERATIONS, limited_memory_max_history=20, tol=1e-6)
    design, check = _designed(config, system, reference, settings, options)
    spec = GaitSpec(choice, system.variant, design.gait, config.epsilon, None, design.x_minus, Path(config.subject))
    out = CollocationOptimizeResult(spec, design, check, reference, correlations_of(reference.data, design.gait),
                                    list(system.robot.coordinates))
    path = config.output or Path("out") / f"{Path(config.subject).stem}.{system.robot.name}.collocation.optimize.h5"
    out.write(path, as_dict(config), {"subject": config.subject})
    out.artifact = path
    return out
