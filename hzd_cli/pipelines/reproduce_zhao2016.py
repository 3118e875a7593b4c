"""Reproduction of Zhao, Horn, Reher, Paredes, Ames, "Multi-Contact Bipedal Robotic Locomotion"
(2016): AMBER2's three-domain human-inspired gait (Appendix A, Ex. 13, Fig. 10 and 11a-b)
and the SLIP walking gait that is ATRIAS's reference (Sect. II-B, Fig. 5), with the paper's
numbers beside ours. Writes ``report.md``, the artifacts and the figures into one folder.

The full run optimizes AMBER2 from the ECWF fit of the mean subject; the fast variant (the
tests') starts from the shipped solution ``robots/amber2/gait_subject_mean.yaml``, so that
its restoration returns at once, and simulates three steps instead of ten.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from hzd_cli.pipelines.experiment import Experiment, run_stages, write_figures
from hzd_cli.pipelines.markdown import figure_list, table
from hzd_cli.pipelines.paper_numbers import ZHAO_AMBER2_MAX_EIGENVALUE, ZHAO_ATRIAS_MAX_EIGENVALUE
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.slip_gait import SlipConfig, run_slip
from hzd_cli.stages.stability import StabilityConfig, run_stability

REPO = Path(__file__).resolve().parents[2]
MEAN_SUBJECT = REPO / "data" / "subject_mean.csv"
AMBER2_START = REPO / "robots" / "amber2" / "gait_subject_mean.yaml"
#: Controller gain of AMBER2's gait [1/s] (its post-impact correction of y1 must keep the heel pressed).
AMBER2_EPSILON = 10.0


def amber2_experiment(out_dir: Path, fast: bool) -> Experiment:
    """optimize (HIO) -> simulate -> stability for AMBER2 on the mean subject; a failing stage is recorded."""
    exp = Experiment("amber2.subject_mean", seconds={})
    out_dir.mkdir(parents=True, exist_ok=True)
    stages = (
        ("optimize", lambda: run_optimize(OptimizeConfig(
            subject=MEAN_SUBJECT, robot="amber2", epsilon=AMBER2_EPSILON, start=AMBER2_START if fast else None,
            max_iterations=0 if fast else OptimizeConfig.max_iterations,
            output=out_dir / "amber2.optimize.h5"))),
        ("simulate", lambda: run_simulate(SimulateConfig(gait=exp.optimize.artifact, steps=3 if fast else 10,
                                                         output=out_dir / "amber2.simulate.h5"))),
        ("stability", lambda: run_stability(StabilityConfig(gait=exp.optimize.artifact,
                                                            output=out_dir / "amber2.stability.h5"))),
    )
    run_stages(exp, stages)
    if exp.optimize is not None:
        (out_dir / "amber2_gait.yaml").write_text(yaml.safe_dump(exp.optimize.spec.to_gait_yaml(), sort_keys=False))
    return exp


def reproduce_zhao2016(out_dir: Path, fast: bool = False, starts: int = 3) -> tuple[str, dict]:
    """Run the experiments; return the Markdown report and a summary of the key numbers."""
    out_dir.mkdir(parents=True, exist_ok=True)
    amber = amber2_experiment(out_dir / "amber2", fast)
    figures = write_figures(amber, out_dir / "figures" / "amber2") if amber.optimize else []
    slip = run_slip(SlipConfig(output=out_dir / "atrias" / "slip.h5"))
    sections = ["# Zhao et al. 2016 reproduced with hzd", _preamble(fast), amber2_section(amber),
                "## AMBER2 figures (Fig. 10, 11a-b)\n\n" + figure_list(figures, out_dir), slip_section(slip),
                ATRIAS_STATUS]
    summary = {"amber2_success": bool(amber.optimize and amber.optimize.result.success),
               "amber2_max_eigenvalue": amber.max_eigenvalue, "amber2_error": amber.error,
               "amber2_correlations": amber.optimize.correlations if amber.optimize else {},
               "slip_max_eigenvalue": float(max(abs(slip.gait.eigenvalues)))}
    return "\n\n".join(sections) + "\n", summary


def _preamble(fast: bool) -> str:
    variant = ("the fast variant (AMBER2 warm-started from the shipped solution, three simulated steps)" if fast else
               "the full run (AMBER2 optimized from the ECWF fit of the human data, ten simulated steps)")
    return (f"This is {variant}, on `data/subject_mean.csv` (the nine Fukuchi et al. 2018 trials pooled, 36 steps) "
            "and hzd's human-proportioned AMBER2 model (`robots/amber2`, the hardware's parameters are unpublished). "
            "The data have no trunk markers: the torso's reference is an upright trunk, and its correlation is not "
            "defined.")


def amber2_section(exp: Experiment) -> str:
    if exp.optimize is None:
        return f"## AMBER2: human-inspired optimization (Appendix A)\n\nFailed: {exp.error}"
    r = exp.optimize.result
    rows = [[n, c] for n, c in exp.optimize.correlations.items()]
    sim = exp.simulate.metrics() if exp.simulate else {}
    checks = [["largest equality residual (absolute)", r.max_equality, "below 1e-6 (the issue)"],
              ["smallest inequality margin", r.worst_inequality, ">= 0"],
              ["cost (57)", r.cost, "-"],
              ["time of the optimization [s] (fast variant: a warm start)", r.seconds, "-"],
              ["simulated steps, all admissible", sim.get("steps"), "-"],
              ["max Poincare eigenvalue magnitude", exp.max_eigenvalue, ZHAO_AMBER2_MAX_EIGENVALUE]]
    return ("## AMBER2: human-inspired optimization (Appendix A)\n\n"
            + table(["quantity", "ours", "paper"], checks)
            + "\n\nCorrelation of each robot output with the human output over the step (Fig. 11a-b):\n\n"
            + table(["output", "correlation"], rows)
            + (f"\n\nStopped: {exp.error}" if exp.error else ""))


def slip_section(slip) -> str:
    return ("## ATRIAS's reference: the SLIP walking gait (Sect. II-B, Fig. 5)\n\n"
            + slip.report().replace("\n", "\n\n"))


ATRIAS_STATUS = ("## ATRIAS: SLIP-inspired optimization (Appendix B)\n\n"
                 f"The paper's gait has largest Poincare eigenvalue magnitude {ZHAO_ATRIAS_MAX_EIGENVALUE} at "
                 "eps = 100. hzd's SLIP-inspired problem (SC1-SC9, `hzd_cli/model/slip_inspired_optimization.py`) "
                 "has not been solved yet, so there is no ATRIAS gait to simulate or compare here.")
