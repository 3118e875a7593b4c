"""Reproduction of Zhao, Horn, Reher, Paredes, Ames, "Multi-Contact Bipedal Robotic Locomotion"
(2016): AMBER2's three-domain human-inspired gait (Appendix A, Ex. 13, Fig. 10 and 11a-b),
the SLIP walking gait that is ATRIAS's reference (Sect. II-B, Fig. 5) and ATRIAS's two-domain
SLIP-inspired gait (Appendix B, Ex. 14, Fig. 11c-d), with the paper's numbers beside ours.
Writes ``report.md``, the artifacts and the figures into one folder.

AMBER2's gait is designed for the mean subject by direct collocation (``hzd optimize --robot amber2``,
docs/collocation.md): from the human fit in the full run; the fast one (CI's make reproduce-fast)
starts from the robot YAML's ``design:`` (``robots/amber2/design_subject_mean.yaml``, a design from
the fit) and simulates three steps instead of ten: the design from the fit is path-dependent at
rounding level (docs/collocation.md), and a check must not rest on it. Its correlations with the
human data stand beside those of the shipped HIO gait ``robots/amber2/gait_subject_mean.yaml`` (Zhao's problem (52)
from earlier solutions, with its cost phase): Zhao's Fig. 11a-b give curves, not numbers. ATRIAS
starts from its shipped solution in both (its robot YAML's ``start:``); its perturbed walk (Fig.
11c) has :data:`ATRIAS_PERTURBED_STEPS` steps in both.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

from hzd_cli.errors import HzdError
from hzd_cli.io.artifact import write_text_atomic
from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.shipped_files import DATA_DIR, ROBOTS_DIR
from hzd_cli.model.optimization.design_check import STEP_TOLERANCE
from hzd_cli.model.optimization.gait_design import DESIGN_TOLERANCE
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.pipelines.reproduce.checks import Check, quotes, stable
from hzd_cli.pipelines.reproduce.experiment import Experiment, run_stages, write_figures
from hzd_cli.pipelines.reproduce.markdown import figure_list, table
from hzd_cli.pipelines.reproduce.paper_numbers import (
    ZHAO_AMBER2_MAX_EIGENVALUE,
    ZHAO_ATRIAS_MAX_EIGENVALUE,
)
from hzd_cli.stages.figures.plot import FiguresConfig, run_figures
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.multi_domain_result import MULTI_DOMAIN_TOL, correlations_of
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.slip_gait import SlipConfig, run_slip
from hzd_cli.stages.stability import StabilityConfig, run_stability

MEAN_SUBJECT = DATA_DIR / "subject_mean.csv"
#: The shipped HIO gait of the mean subject, whose correlations the report shows beside the design's.
AMBER2_HIO_GAIT = ROBOTS_DIR / "amber2" / "gait_subject_mean.yaml"
#: Controller gain of ATRIAS's gait [1/s]: Zhao's (Ex. 14). The orbit lies on PZ and does not depend on
#: eps, its Poincare eigenvalues do: the robot YAML's start is stable here (docs/multi_domain.md).
ATRIAS_EPSILON = 100.0
#: Perturbation of the start of Fig. 11c: the torso pitched and the stance thigh link turned [rad]
#: (with 0.003 and 0.002 the walk settled into a period-two orbit, step times 0.366 / 0.374 s).
ATRIAS_PERTURBATION = ["base_pitch=0.001", "left_thigh=0.001"]
#: Steps of the perturbed walk (|y2| peaks at step 3, ~1e-3 rad, then falls with |lambda| ~0.86 per step).
ATRIAS_PERTURBED_STEPS = 30


def gait_experiment(name: str, out_dir: Path, optimize: OptimizeConfig, steps: int) -> Experiment:
    """optimize -> simulate -> stability of one multi-domain gait, its gait also written as YAML;
    a failing stage is recorded. Files are ``<robot>.<stage>.h5`` in out_dir."""
    exp = Experiment(name, seconds={})
    out_dir.mkdir(parents=True, exist_ok=True)
    robot = optimize.robot
    stages = (
        ("optimize", lambda: run_optimize(replace(optimize, output=out_dir / f"{robot}.optimize.h5"))),
        ("simulate", lambda: run_simulate(SimulateConfig(gait=exp.optimize.artifact, steps=steps,
                                                         output=out_dir / f"{robot}.simulate.h5"))),
        ("stability", lambda: run_stability(StabilityConfig(gait=exp.optimize.artifact,
                                                            output=out_dir / f"{robot}.stability.h5"))),
    )
    run_stages(exp, stages)
    if exp.optimize is not None:
        write_text_atomic(out_dir / f"{robot}_gait.yaml", yaml.safe_dump(exp.optimize.spec.to_gait_yaml(), sort_keys=False))
    return exp


def amber2_experiment(out_dir: Path, fast: bool) -> Experiment:
    """AMBER2's gait on the mean subject by direct collocation: from its human fit, or in the fast
    variant from the robot YAML's ``design:``."""
    config = OptimizeConfig(subject=MEAN_SUBJECT, robot="amber2", method="collocation", from_scratch=not fast)
    return gait_experiment("amber2.subject_mean", out_dir, config, 3 if fast else 10)


def hio_correlations(data: HumanOutputs) -> dict[str, float]:
    """Correlations of the shipped HIO gait's outputs with the human outputs ``data`` (the design's)."""
    return correlations_of(data, load_gait(AMBER2_HIO_GAIT).gait)


def atrias_experiment(out_dir: Path, fast: bool) -> tuple[Experiment, object | None]:
    """ATRIAS's SLIP-inspired gait from its shipped solution at Zhao's eps and a simulation from a
    perturbed start (Fig. 11c); a failing stage is recorded."""
    config = OptimizeConfig(robot="atrias", epsilon=ATRIAS_EPSILON, max_iterations=0)
    exp = gait_experiment("atrias.slip", out_dir, config, 3 if fast else 10)
    perturbed = None
    if exp.optimize is not None:
        try:
            perturbed = run_simulate(SimulateConfig(gait=exp.optimize.artifact, steps=ATRIAS_PERTURBED_STEPS,
                                                    perturb=ATRIAS_PERTURBATION, unilateral=False,
                                                    output=out_dir / "atrias.perturbed.simulate.h5"))
        except HzdError as error:
            exp.error = exp.error or f"perturbed simulate: {error}"
    return exp, perturbed


def step_output_errors(sim) -> list[float]:
    """Largest |y2| [rad] of each simulated step (Fig. 11c: the outputs converge)."""
    steps: dict[int, float] = {}
    for seg in sim.trajectory.segments:
        y2 = seg.samples.get("y2")
        if y2 is not None and y2.size:
            steps[seg.step] = max(steps.get(seg.step, 0.0), float(np.max(np.abs(y2))))
    return [steps[k] for k in sorted(steps)]


def reproduce_zhao2016(out_dir: Path, fast: bool = False, starts: int = 3) -> tuple[str, dict, list[Check]]:
    """Run the experiments; return the Markdown report, a summary of the key numbers and the checks."""
    out_dir.mkdir(parents=True, exist_ok=True)
    amber = amber2_experiment(out_dir / "amber2", fast)
    hio = hio_correlations(amber.optimize.reference.data) if amber.optimize else {}
    figures = write_figures(amber, out_dir / "figures" / "amber2") if amber.optimize else []
    slip = run_slip(SlipConfig(output=out_dir / "atrias" / "slip.h5"))
    atrias, perturbed = atrias_experiment(out_dir / "atrias", fast)
    errors = step_output_errors(perturbed) if perturbed is not None else []
    atrias_figures = write_figures(atrias, out_dir / "figures" / "atrias") if atrias.optimize else []
    if perturbed is not None:
        atrias_figures += run_figures(FiguresConfig(artifact=perturbed.artifact,
                                                    output=out_dir / "figures" / "atrias" / "perturbed")).files
    sections = ["# Zhao et al. 2016 reproduced with hzd", _preamble(fast), amber2_section(amber, hio),
                "## AMBER2 figures (Fig. 10, 11a-b)\n\n" + figure_list(figures, out_dir), slip_section(slip),
                atrias_section(atrias, errors),
                "## ATRIAS figures (Fig. 11c-d)\n\n" + figure_list(atrias_figures, out_dir)]
    summary = {"amber2_success": amber.optimize is not None,
               "amber2_max_eigenvalue": amber.max_eigenvalue, "amber2_error": amber.error,
               "amber2_correlations": amber.optimize.correlations if amber.optimize else {},
               "amber2_hio_correlations": hio,
               "slip_max_eigenvalue": float(max(abs(slip.gait.eigenvalues))),
               "atrias_success": bool(atrias.optimize and atrias.optimize.result.success),
               "atrias_max_eigenvalue": atrias.max_eigenvalue, "atrias_error": atrias.error,
               "atrias_contraction": atrias.stability.contraction if atrias.stability else None,
               "atrias_perturbed_step_errors": errors,
               "atrias_steps": atrias.simulate.metrics()["steps"] if atrias.simulate else 0}
    nan = float("nan")
    knee = summary["amber2_correlations"].get("theta_sk", nan) - hio.get("theta_sk", nan)
    checks = [*design_checks(amber), stable("Ex. 13: AMBER2's gait stable; its max abs eigenvalue",
                                            amber.max_eigenvalue),
              above("Fig. 11a: AMBER2's hip velocity follows the human's; correlation of p_hip_lin",
                    summary["amber2_correlations"].get("p_hip_lin", nan), 0.99),
              above("Fig. 11b: AMBER2's stance knee follows the human's more closely than the shipped HIO gait's; "
                    "the difference of their correlations", knee, 0.0),
              *constraint_checks("ATRIAS", atrias),
              stable(f"Ex. 14: ATRIAS's gait stable at Zhao's eps = {ATRIAS_EPSILON:g}; its max abs eigenvalue",
                     atrias.max_eigenvalue),
              Check("ATRIAS: the perturbed simulation of the stability check contracts; its contraction",
                    atrias.stability.contraction if atrias.stability else nan, high=1.0),
              Check(f"Fig. 11c: the perturbed walk converges; largest abs(y2) of step {ATRIAS_PERTURBED_STEPS} over "
                    "that of any step", errors[-1] / max(errors) if errors and max(errors) > 0 else nan, high=0.05)]
    text = "\n\n".join(sections) + "\n"
    checks += outcome_checks(out_dir, summary, text, 3 if fast else 10)
    return text, summary, checks


#: Smallest size of a written figure that shows more than empty axes [bytes].
MIN_FIGURE_BYTES = 10_000


def above(claim: str, value: float, bound: float) -> Check:
    """``value > bound`` (strictly) as a check: its low is the next float above ``bound``."""
    return Check(claim, float(value), low=math.nextafter(bound, math.inf))


def outcome_checks(out_dir: Path, summary: dict, text: str, steps: int) -> list[Check]:
    """The checks beyond the reproduced numbers, which CI's `make reproduce-fast` enforces: both
    optimizers report success and every AMBER2 stage ran, ATRIAS walks its steps and its perturbed
    walk has every step, the eigenvalues are positive (a computed map), the report quotes Zhao's
    eigenvalues, and the gait YAML and the figures of Fig. 11 are written."""
    def flag(ok: bool) -> float:
        return 1.0 if ok else 0.0

    def size(path: Path) -> float:
        return float(path.stat().st_size) if path.is_file() else 0.0

    figures = out_dir / "figures"
    quoted = ["3.422e-09", "0.7135", "eps = 100, Zhao's gain"]          # Ex. 13, Ex. 14 as the table prints them
    return [Check("AMBER2: a design passed its check (1 = yes)", flag(summary["amber2_success"]), low=1.0),
            Check("AMBER2: every stage ran (1 = yes)", flag(summary["amber2_error"] is None), low=1.0),
            above("AMBER2: its max abs eigenvalue is positive (a computed map)", summary["amber2_max_eigenvalue"], 0.0),
            Check("ATRIAS: the optimizer reports success (1 = yes)", flag(summary["atrias_success"]), low=1.0),
            Check(f"ATRIAS: simulated steps, all admissible (exactly {steps})", summary["atrias_steps"],
                  low=steps, high=steps + 1),
            above("ATRIAS: its max abs eigenvalue is positive (a computed map)", summary["atrias_max_eigenvalue"], 0.0),
            Check(f"Fig. 11c: the perturbed walk has every step (exactly {ATRIAS_PERTURBED_STEPS})",
                  len(summary["atrias_perturbed_step_errors"]), low=ATRIAS_PERTURBED_STEPS,
                  high=ATRIAS_PERTURBED_STEPS + 1),
            quotes("report: quotes Zhao's eigenvalues (Ex. 13, Ex. 14) and names Zhao's gain", text, quoted),
            Check("AMBER2's gait written as YAML (amber2/amber2_gait.yaml; 1 = yes)",
                  flag((out_dir / "amber2" / "amber2_gait.yaml").is_file()), low=1.0),
            above("Fig. 11a-b: AMBER2's simulated outputs figure [bytes]",
                  size(figures / "amber2" / "simulate" / "simulate_outputs.png"), MIN_FIGURE_BYTES),
            above("Fig. 11d: ATRIAS's CoM paths figure [bytes]",
                  size(figures / "atrias" / "optimize" / "optimize_com_paths.png"), MIN_FIGURE_BYTES),
            above("Fig. 11c: ATRIAS's perturbed walk's outputs figure [bytes]",
                  size(figures / "atrias" / "perturbed" / "simulate_outputs.png"), MIN_FIGURE_BYTES)]


def constraint_checks(robot: str, exp: Experiment) -> list[Check]:
    """The optimizer's solution of a gait meets its constraints (the rows of :func:`gait_checks`)."""
    result = exp.optimize.result if exp.optimize is not None else None
    return [Check(f"{robot}: largest equality residual of the optimizer's solution (the issue's tolerance)",
                  result.max_equality if result else float("nan"), high=MULTI_DOMAIN_TOL),
            Check(f"{robot}: smallest inequality margin of the optimizer's solution (violated by at most that)",
                  result.worst_inequality if result else float("nan"), low=-MULTI_DOMAIN_TOL)]


def design_checks(exp: Experiment) -> list[Check]:
    """A collocation design meets its rows and its simulated step is the designed one."""
    out = exp.optimize
    return [Check("AMBER2: largest violation of the design's rows (the design's tolerance)",
                  out.design.max_violation if out else float("nan"), high=DESIGN_TOLERANCE),
            Check("AMBER2: largest difference of the simulated step from the designed one (the check's tolerance)",
                  out.check.state_difference if out else float("nan"), high=STEP_TOLERANCE)]


def _preamble(fast: bool) -> str:
    variant = ("the fast variant (three simulated steps of each gait; AMBER2 designed from its robot YAML's "
               "design `robots/amber2/design_subject_mean.yaml`, which `hzd optimize --robot amber2 --from-scratch` "
               "wrote from the fit)"
               if fast else "the full run (ten simulated steps; AMBER2 designed from the human fit)")
    return (f"This is {variant}, on `data/subject_mean.csv` (the nine Fukuchi et al. 2018 trials pooled, 36 steps) "
            "and hzd's human-proportioned AMBER2 model (`robots/amber2`, the hardware's parameters are unpublished). "
            "The data have no trunk markers: the torso's reference is an upright trunk, and its correlation is not "
            "defined.")


def gait_checks(exp: Experiment, cost: str, start: str, eigenvalue: str, paper_eigenvalue: float | str) -> list[list]:
    """The rows every gait's table has: constraints, cost, time, steps, the largest eigenvalue."""
    r = exp.optimize.result
    sim = exp.simulate.metrics() if exp.simulate else {}
    return [["largest equality residual (absolute)", r.max_equality, f"below {MULTI_DOMAIN_TOL:g} (the issue)"],
            ["smallest inequality margin", r.worst_inequality, f">= -{MULTI_DOMAIN_TOL:g}"],
            [cost, r.cost, "-"],
            [f"time of the optimization [s] ({start})", r.seconds, "-"],
            ["simulated steps, all admissible", sim.get("steps"), "-"],
            [eigenvalue, exp.max_eigenvalue, paper_eigenvalue]]


def amber2_section(exp: Experiment, hio: dict[str, float]) -> str:
    """The AMBER2 table of a collocation design and its correlations beside the shipped HIO gait's."""
    if exp.optimize is None:
        return f"## AMBER2: human-inspired optimization (Appendix A)\n\nFailed: {exp.error}"
    d, c = exp.optimize.design, exp.optimize.check
    n, m, nnz = d.size
    sim = exp.simulate.metrics() if exp.simulate else {}
    rows = [["largest violation of the design's rows", d.max_violation, f"below {DESIGN_TOLERANCE:g}"],
            ["simulated minus designed step (state)", c.state_difference, f"below {STEP_TOLERANCE:g}"],
            ["cost (57)", d.cost, "-"],
            ["NLP: variables, constraints, Jacobian nonzeros", f"{n}, {m}, {nnz}", "-"],
            [f"IPOPT ({d.status})", f"{d.iterations} iterations", "-"],
            ["time of the optimization with its check [s]", f"{exp.seconds.get('optimize', float('nan')):.1f}", "-"],
            ["simulated steps, all admissible", sim.get("steps"), "-"],
            ["max Poincare eigenvalue magnitude", exp.max_eigenvalue, ZHAO_AMBER2_MAX_EIGENVALUE]]
    design = exp.optimize.correlations
    correlations = [[k, v, hio.get(k, float("nan"))] for k, v in design.items()]
    return ("## AMBER2: human-inspired optimization (Appendix A)\n\n"
            f"Designed from the human fit by direct collocation (Hermite-Simpson, IPOPT; docs/collocation.md), "
            f"eps = {exp.optimize.spec.epsilon:g}.\n\n"
            + table(["quantity", "ours", "paper"], rows)
            + "\n\nCorrelation of each robot output with the human output over the step (Zhao's Fig. 11a-b show "
              "the curves), beside the shipped HIO gait's (`robots/amber2/gait_subject_mean.yaml`):\n\n"
            + table(["output", "collocation from the fit", "shipped HIO gait"], correlations)
            + (f"\n\nStopped: {exp.error}" if exp.error else ""))


def slip_section(slip) -> str:
    return ("## ATRIAS's reference: the SLIP walking gait (Sect. II-B, Fig. 5)\n\n"
            + slip.report().replace("\n", "\n\n"))


def atrias_section(exp: Experiment, errors: list[float]) -> str:
    """The ATRIAS table; ``errors`` are the perturbed walk's largest |y2| per step (empty if it failed)."""
    if exp.optimize is None:
        return f"## ATRIAS: SLIP-inspired optimization (Appendix B)\n\nFailed: {exp.error}"
    com = exp.optimize.result.curves
    checks = gait_checks(exp, "cost (59) [m^2]", "from the shipped solution",
                         f"max Poincare eigenvalue magnitude (eps = {ATRIAS_EPSILON:g}, Zhao's gain)",
                         ZHAO_ATRIAS_MAX_EIGENVALUE)
    if errors:
        checks += [[f"perturbed start (Fig. 11c: {', '.join(ATRIAS_PERTURBATION)}): largest abs(y2) [rad] in "
                    f"step 1, in any step, in step {len(errors)}",
                    f"{errors[0]:.2e}, {max(errors):.2e}, {errors[-1]:.2e}", "-"]]
    checks += [["largest distance of the CoM (kinematic, as in (59)) from the SLIP's over the step [m]",
                float(np.max(np.hypot(com["com_x_robot"] - com["com_x_slip"], com["com_z_robot"] - com["com_z_slip"]))),
                "-"]]
    return ("## ATRIAS: SLIP-inspired optimization (Appendix B)\n\n"
            "Zhao's problem (63) with periodicity over four steps as an equality (Zhao checks it afterwards), "
            f"springs damped as in the OSU simulator (robots/atrias/README.md), solved from the robot YAML's start "
            f"`robots/atrias/gait_slip_eps100.yaml` (hzd's design from the kinematic SLIP-like start) in both "
            f"variants, at Zhao's eps = {ATRIAS_EPSILON:g}. The orbit lies on PZ, so it is the same for every eps; "
            f"its Poincare eigenvalues are not (docs/multi_domain.md).\n\n"
            + table(["quantity", "ours", "paper"], checks)
            + (f"\n\nStopped: {exp.error}" if exp.error else ""))
