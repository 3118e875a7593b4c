"""Reproduction of Jiang, Patrick, Zhao, Ames, "Outputs of Human Walking for Bipedal Robotic
Controller Design": the seven candidate outputs fitted on the mean subject (Table II) and
the six output combinations optimized with PHZD, checked for stability and ranked by
cost (Table III), on our mean subject (all nine Fukuchi trials pooled), with the paper's
numbers beside ours (its hip angle converted to Ames's sign).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.io.shipped_files import DATA_DIR
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.outputs.definitions import COMBINATIONS, JIANG_CANDIDATES
from hzd_cli.pipelines.reproduce.checks import Check, quotes, stable
from hzd_cli.pipelines.reproduce.experiment import (
    Experiment,
    run_experiment,
    write_figures,
)
from hzd_cli.pipelines.reproduce.markdown import figure_list, span, table
from hzd_cli.pipelines.reproduce.paper_numbers import (
    JIANG_TABLE2,
    JIANG_TABLE3,
    jiang_to_ames_hip,
)
from hzd_cli.stages.fit import fit_subject

MEAN_SUBJECT = DATA_DIR / "subject_mean.csv"


def reproduce_jiang2012(out_dir: Path, fast: bool = False, starts: int = 3) -> tuple[str, dict, list[Check]]:
    """Run the experiments; return the Markdown report, a summary of the key numbers and the checks."""
    out_dir.mkdir(parents=True, exist_ok=True)
    combos = ("Y1", "Y6") if fast else tuple(COMBINATIONS)
    runs = {c: run_experiment(MEAN_SUBJECT, out_dir / "gaits", combination=c, starts=1 if fast else starts,
                              steps=3 if fast else 10) for c in combos}
    ranking = sorted((c for c in combos if runs[c].optimize), key=lambda c: runs[c].optimize.result.cost)
    best = runs[ranking[0]] if ranking else None
    figures = write_figures(best, out_dir / "figures" / best.name) if best else []
    sections = ["# Jiang et al. 2012 reproduced with hzd", _preamble(fast), fits_section(), combinations_section(runs),
                ranking_section(runs, ranking),
                f"## Figures of the best combination ({ranking[0] if ranking else '-'})\n\n"
                + figure_list(figures, out_dir)]
    summary = {"combinations": list(combos), "ranking": ranking,
               "costs": {c: runs[c].optimize.result.cost for c in ranking},
               "all_stable": all(r.stability is not None and r.stability.result.stable for r in runs.values()),
               "max_eigenvalue": {c: r.max_eigenvalue for c, r in runs.items()}}
    checks = [stable(f"Table III: every combination stable; max abs eigenvalue of {c}", r.max_eigenvalue)
              for c, r in runs.items()]
    checks.append(Check("Table III: Y6 has the lowest cost; its rank among ours (1 = lowest)",
                        ranking.index("Y6") + 1.0 if "Y6" in ranking else float("nan"), low=1.0, high=2.0))
    text = "\n\n".join(sections) + "\n"
    checks.append(quotes("report: Table III's cost of Y6 beside ours, in the combinations' table", text,
                         [f"{JIANG_TABLE3['Y6'][0]:.4f}", "| Y |"]))
    return text, summary, checks


def _preamble(fast: bool) -> str:
    variant = "the fast variant (Y1 and Y6 only)" if fast else "the full run (all six combinations)"
    return (f"This is {variant}, on `data/subject_mean.csv` (the nine Fukuchi et al. 2018 trials pooled, 36 steps) "
            "and the kneed biped with its mean segment lengths (nominal 70 kg). Jiang measures theta_hip the other "
            "way round; their parameters are converted (a1, a3, a5 negated) before comparison. The cost (11) sums over "
            "the samples, so its scale follows the number of samples (ours: 101 per step; the paper's data were "
            "recorded at 480 frames per second): compare rankings and correlations, not cost values.")


def fits_section() -> str:
    subject = read_subject_csv(MEAN_SUBJECT)
    fit = fit_subject(subject, JIANG_CANDIDATES, "cwf")
    rows = []
    for name in JIANG_CANDIDATES:
        ours = fit.fits[name]
        params, cor = JIANG_TABLE2[name]
        paper = jiang_to_ames_hip(params) if name == "theta_hip" else params
        rows.append([name, " ".join(f"{a:.4f}" for a in ours.params), ours.correlation,
                     " ".join(f"{a:.4f}" for a in paper), cor])
    ours = [fit.fits[n].correlation for n in JIANG_CANDIDATES]
    return ("## The seven candidate outputs fitted on the mean subject (Table II)\n\n"
            + table(["output", "ours: v or a1..a5", "ours: cor.", "paper: v or a1..a5", "paper: cor."], rows)
            + f"\n\nCorrelations: ours {span(ours)}; the paper reports all above 0.99.")


def combinations_section(runs: dict[str, Experiment]) -> str:
    rows = []
    for combo, run in runs.items():
        paper_cost, paper_cor = JIANG_TABLE3[combo]
        if run.optimize is None:
            rows.append([combo, "failed: " + (run.error or ""), None, None, paper_cost, None, None])
            continue
        r = run.optimize.result
        cors = " ".join(f"{r.correlations[n]:.4f}" for n in COMBINATIONS[combo])
        rows.append([combo, ", ".join(COMBINATIONS[combo]), r.cost, cors, paper_cost,
                     " ".join(f"{paper_cor[n]:.4f}" for n in COMBINATIONS[combo]), run.max_eigenvalue])
    return ("## PHZD optimization per output combination (Table III)\n\n"
            + table(["Y", "outputs", "ours: cost", "ours: cor.", "paper: cost", "paper: cor.", "ours: max abs eig."],
                    rows))


def ranking_section(runs: dict[str, Experiment], ranking: list[str]) -> str:
    paper_ranking = sorted(JIANG_TABLE3, key=lambda c: JIANG_TABLE3[c][0])
    stable = [c for c, r in runs.items() if r.stability and r.stability.result.stable]
    ours = ", ".join(f"{c} ({runs[c].optimize.result.cost:.3f})" for c in ranking)
    paper = ", ".join(f"{c} ({JIANG_TABLE3[c][0]:.2f})" for c in paper_ranking if c in runs)
    speeds = [r.simulate.metrics()["max_joint_speed_last_step"] for r in runs.values() if r.simulate]
    return ("## Ranking by cost\n\n"
            f"Ours: {ours}.\n\nPaper: {paper}.\n\n"
            f"Stable (all Poincare eigenvalue magnitudes below 1): {len(stable)} of {len(runs)} "
            f"({', '.join(stable)}); the paper finds all six stable and Y6 = {{linearized p_hip, theta_hip, theta_sk, "
            f"theta_nsk}} best with cost 1.53. Max joint speed on the orbits: {span(speeds)} rad/s; "
            f"largest eigenvalue magnitude: {max((r.max_eigenvalue for r in runs.values()), default=np.nan):.4f}.")
