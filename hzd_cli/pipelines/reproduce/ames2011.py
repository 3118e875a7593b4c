"""Reproduction of Ames 2011, "First Steps Toward Automatically Generating Bipedal Robotic
Walking from Human Data": Tables 1-2, Sect. 4 (walking without HZD), Sect. 6 (stable PHZD
gaits for every subject, the under-actuated ankle), on the shipped subjects, with the
paper's numbers beside ours. Writes ``report.md`` and the artifacts into one folder.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.io.shipped_files import CONFIGS_DIR, DATA_DIR
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.stability.poincare import section_point, stability
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.pipelines.reproduce.checks import Check, quotes, stable
from hzd_cli.pipelines.reproduce.experiment import (
    Experiment,
    run_experiment,
    write_figures,
)
from hzd_cli.pipelines.reproduce.markdown import figure_list, span, table
from hzd_cli.pipelines.reproduce.paper_numbers import (
    AMES_SPEED,
    AMES_TABLE1,
    AMES_TABLE1_COST,
    AMES_TABLE2,
    AMES_TABLE2_COST,
)
from hzd_cli.stages.figures.plot import FiguresConfig, run_figures
from hzd_cli.stages.simulate import SimulateConfig, run_simulate

OUTPUTS = ("p_hip", "m_nsl", "theta_sk", "theta_nsk")


def subjects(fast: bool) -> list[Path]:
    """The shipped subject files (fast: subject 1 only)."""
    data = DATA_DIR
    if fast:
        return [data / "subject1.csv"]
    numbered = sorted(data.glob("subject[0-9]*.csv"), key=lambda p: int(p.stem[7:]))
    return numbered + [data / "subject_mean.csv"]


def reproduce_ames2011(out_dir: Path, fast: bool = False, starts: int = 3) -> tuple[str, dict, list[Check]]:
    """Run the experiments; return the Markdown report, a summary of the key numbers and the checks."""
    out_dir.mkdir(parents=True, exist_ok=True)
    steps = 3 if fast else 10
    runs = [run_experiment(s, out_dir / "gaits", starts=1 if fast else starts, steps=steps) for s in subjects(fast)]
    figures = write_figures(runs[0], out_dir / "figures" / runs[0].name)
    nonhzd = non_hzd_experiment(8 if fast else 60, out_dir)
    under = None if fast else run_experiment(DATA_DIR / "subject1.csv", out_dir / "gaits", actuation="under",
                                             starts=1, steps=steps)
    sections = ["# Ames 2011 reproduced with hzd", _preamble(fast), fits_section(runs), phzd_section(runs),
                published_section(), walking_section(runs), nonhzd_section(nonhzd, runs), under_section(under),
                figures_section(figures + nonhzd["figures"], out_dir)]
    summary = {"subjects": len(runs), "failed": [r.name for r in runs if r.error],
               "all_stable": all(r.stability is not None and r.stability.result.stable for r in runs),
               "max_eigenvalue": max((r.max_eigenvalue for r in runs if r.stability), default=float("nan")),
               "non_hzd_first_step_speed": nonhzd["first_speed"], "non_hzd_orbit_speed": nonhzd["orbit_speed"]}
    checks = [stable(f"Sect. 6: every gait stable; max abs eigenvalue of {r.name}", r.max_eigenvalue) for r in runs]
    checks.append(Check("Sect. 4: the non-HZD gait's largest joint speed in its first step, more than 12 [rad/s]",
                        nonhzd["first_speed"], low=AMES_SPEED["non_hzd_max_joint_speed"]))
    if under is not None:
        checks.append(stable("Sect. 6: the under-actuated gait stable; its max abs eigenvalue", under.max_eigenvalue))
    text = "\n\n".join(s for s in sections if s) + "\n"
    checks.append(quotes("report: Table 2's row of the paper's subject 1 with its cost beside ours", text,
                         ["| paper S1 |", f"{AMES_TABLE2_COST[1]:.4f}", "| subject |"]))
    return text, summary, checks


def _preamble(fast: bool) -> str:
    variant = "the fast variant (subject 1, fewer steps, no under-actuated run)" if fast else "the full run"
    return (f"This is {variant}. Robots are the kneed biped of Ames Fig. 1 built from each subject's segment lengths "
            "(nominal 70 kg, Winter's mass fractions, point masses at the segment midpoints); outputs are Ames's "
            "{p_hip, m_nsl, theta_sk, theta_nsk} (Jiang's Y1). The subjects are ours (Fukuchi et al. 2018, BMClab), "
            "not the paper's, so parameters differ; the paper's numbers are the reference for the ranges and claims.")


def fits_section(runs: list[Experiment]) -> str:
    rows = []
    for r in runs:
        if r.fit:
            rows.append([r.fit.subject, r.fit.cost] + [r.fit.fits[o].correlation for o in OUTPUTS])
    for s, table1 in AMES_TABLE1.items():
        rows.append([f"paper S{s}", AMES_TABLE1_COST[s]] + [table1[o][1] for o in OUTPUTS])
    ours = [r.fit.fits[o].correlation for r in runs if r.fit for o in OUTPUTS]
    paper = [AMES_TABLE1[s][o][1] for s in AMES_TABLE1 for o in OUTPUTS]
    return ("## Canonical walking functions fitted to the human outputs (Table 1)\n\n"
            + table(["subject", "cost (11)"] + [f"cor. {o}" for o in OUTPUTS], rows)
            + f"\n\nCorrelations: ours {span(ours)}, paper {span(paper)}.")


def phzd_section(runs: list[Experiment]) -> str:
    rows = []
    for r in runs:
        o = r.optimize
        if o is None:
            rows.append([r.name, "failed: " + (r.error or "")] + [None] * 7)
            continue
        p = o.result.point
        rows.append([o.subject_name, o.result.cost] + [o.result.correlations[n] for n in OUTPUTS]
                    + [float(max(np.max(np.abs(p.c1)), np.max(np.abs(p.c2)))), p.c3, o.result.seconds])
    for s, table2 in AMES_TABLE2.items():
        rows.append([f"paper S{s}", AMES_TABLE2_COST[s]] + [table2[n][1] for n in OUTPUTS]
                    + [None, None, AMES_SPEED["full_optimization_seconds"]])
    ours_sk = [r.optimize.result.correlations["theta_sk"] for r in runs if r.optimize]
    ours_rest = [r.optimize.result.correlations[n] for r in runs if r.optimize for n in OUTPUTS if n != "theta_sk"]
    return ("## PHZD-constrained fits, Theorem 1 (Table 2)\n\n"
            + table(["subject", "cost (11)"] + [f"cor. {n}" for n in OUTPUTS]
                    + ["max abs (C1),(C2)", "(C3) dh/dt [m/s]", "time [s]"], rows)
            + f"\n\nCorrelations except the stance knee: ours {span(ours_rest)}, paper 0.9850 - 0.9995; stance knee: "
              f"ours {span(ours_sk)}, paper 0.8877 - 0.9185. The paper solves each in about 10 s (Sect. 5).")


def published_section() -> str:
    """Table 2's parameters on the robots of Fig. 2(b): (C1), (C2) residuals for two mass placements."""
    rows = []
    for s in (1, 2, 3):
        gait = load_gait(CONFIGS_DIR / f"ames2011_table2_s{s}_gait.yaml").gait
        cells = [f"S{s}"]
        for placement in ("ames", "winter"):
            system = HybridSystem(load_robot("kneed_biped", published_parameters(f"ames_s{s}", placement)), "full")
            p = PHZDConstraints(system).point(gait)
            cells += [float(np.max(np.abs(p.c1))), float(np.max(np.abs(p.c2)))]
        rows.append(cells)
    return ("## The published Table 2 parameters on the published robots\n\n"
            + table(["subject", "(C1) point masses", "(C2) point masses", "(C1) Winter", "(C2) Winter"], rows)
            + "\n\nWith point masses at the segment midpoints (Ames Fig. 1(b)) the printed four-digit parameters meet "
              "(C1)-(C2) to within their rounding (tests/model/zero_dynamics/test_phzd.py bounds the first-order "
              "effect of the rounding); Winter's centres of mass and radii of gyration leave (C2) off by order one.")


def walking_section(runs: list[Experiment]) -> str:
    rows = []
    for r in runs:
        if r.simulate is None or r.stability is None:
            continue
        m = r.simulate.metrics()
        st = r.stability
        rows.append([r.optimize.subject_name, m["steps"], m["max_abs_y2"], m["max_joint_speed_last_step"],
                     m["min_normal_force"], float(np.max(st.result.magnitudes)), st.contraction, st.seconds])
    stable = sum(1 for r in runs if r.stability and r.stability.result.stable)
    return ("## Stable walking from the optimizer's fixed point (Sect. 6)\n\n"
            + table(["subject", "steps", "max abs y2", "max joint speed [rad/s]", "min normal force [N]",
                     "max abs eigenvalue", "perturbed contraction", "stability time [s]"], rows)
            + f"\n\n{stable} of {len(runs)} gaits are stable (paper: all three). Paper: max joint speed about "
              f"{AMES_SPEED['phzd_max_joint_speed']:.0f} rad/s with PHZD; max abs y2 is zero through impact (Fig. 6).")


def non_hzd_experiment(steps: int, out_dir: Path) -> dict:
    """Sect. 4: Table 1 of subject 1 with alpha_5(m_nsl) = 0.0623, eps = 20, simulated to its orbit
    with the stance foot pinned (the paper's model (1)); then the orbit's fixed point and eigenvalues."""
    gait_file = CONFIGS_DIR / "ames2011_nonhzd_gait.yaml"
    t0 = time.perf_counter()
    sim = run_simulate(SimulateConfig(gait=gait_file, steps=steps, unilateral=False,
                                      output=out_dir / "gaits" / "ames2011_nonhzd.simulate.h5"))
    m = sim.metrics()
    loop = sim.loop
    simulator = Simulator(loop, Tolerances(1e-10, 1e-10), unilateral=False)
    last = loop.system.domains[-1]
    result = stability(lambda x: simulator.run(x, 1, record=False, check=False).step_ends[0], loop.robot,
                       last.contacts, section_point(last), sim.trajectory.step_ends[-1])
    figures = run_figures(FiguresConfig(artifact=sim.artifact, output=out_dir / "figures" / "nonhzd")).files
    return {"first_speed": m["max_joint_speed_first_step"], "orbit_speed": m["max_joint_speed_last_step"],
            "steps": steps, "violations": m["contact_violations"], "stable": result.stable,
            "max_eigenvalue": float(np.max(result.magnitudes)), "seconds": time.perf_counter() - t0,
            "distance": result.distance, "figures": figures}


def figures_section(files: list[Path], out_dir: Path) -> str:
    return "## Figures\n\n" + figure_list(files, out_dir)


def nonhzd_section(nonhzd: dict, runs: list[Experiment]) -> str:
    phzd = runs[0].simulate.metrics() if runs and runs[0].simulate else None
    rows = [["non-HZD (Table 1, alpha_5 = 0.0623)", nonhzd["first_speed"], nonhzd["orbit_speed"],
             nonhzd["max_eigenvalue"], f"> {AMES_SPEED['non_hzd_max_joint_speed']:.0f}"]]
    if phzd:
        rows.append([f"PHZD ({runs[0].optimize.subject_name})", phzd["max_joint_speed_first_step"],
                     phzd["max_joint_speed_last_step"], runs[0].max_eigenvalue,
                     f"about {AMES_SPEED['phzd_max_joint_speed']:.0f}"])
    return ("## Walking without hybrid zero dynamics (Sect. 4)\n\n"
            + table(["gait", "max joint speed, first step [rad/s]", "max joint speed on the orbit [rad/s]",
                     "max abs eigenvalue", "paper [rad/s]"], rows)
            + f"\n\nThe non-HZD gait was simulated for {nonhzd['steps']} steps from the PHZD point of its parameters "
              f"with the stance foot pinned (Ames's model (1)); with unilateral contacts it would violate them "
              f"{nonhzd['violations']} times (a sample pulling on the ground, an impact after which the trailing foot "
              f"moves into it). Its orbit's fixed point (Newton from the last step, distance "
              f"{nonhzd['distance']:.2e}) is {'stable' if nonhzd['stable'] else 'unstable'}.")


def under_section(under: Experiment | None) -> str:
    if under is None:
        return "## Under-actuated ankle (Sect. 6)\n\nSkipped in the fast variant (run `make reproduce-ames2011`)."
    if under.optimize is None:
        return f"## Under-actuated ankle (Sect. 6)\n\nFailed: {under.error}"
    o, st = under.optimize, under.stability
    rows = [[o.subject_name, o.result.cost] + [o.result.correlations[n] for n in OUTPUTS]
            + [o.result.seconds, float(np.max(st.result.magnitudes)) if st else None]]
    rows.append(["paper S1", None, None, None, None, None, AMES_SPEED["under_optimization_seconds"], "< 1"])
    return ("## Under-actuated ankle (Sect. 6)\n\n"
            + table(["subject", "cost (11)"] + [f"cor. {n}" for n in OUTPUTS] + ["time [s]", "max abs eigenvalue"],
                    rows)
            + "\n\nClassical HZD: periodicity of the zero dynamics from the closed-form restricted Poincare map "
              "(hzd_cli/model/hybrid_zero_dynamics.py), stability from the full-order Poincare map.")
