"""Cost of AMBER2's HIO problem (Zhao Appendix A): evaluations, Jacobians, solves.

On the mean subject (eps = 10, the shipped solution robots/amber2/gait_subject_mean.yaml) this
prints the numbers of parameters and constraints, the time of one evaluation of every
constraint in Zhao's construction (points of PZ, the zero dynamics of v- in closed form) and
in the closed loop's (output transients in closed form, v- integrated), of one forward-
difference Jacobian with 1 and 2 worker processes (and their ratio), and, with ``--solve``,
of the solves: from the shipped solution without the cost phase (a warm start: its constraints
hold, so this is the floor), from the human fit (the ECWF fit with the human hip offset and
domain shares), and of another subject (``--subject``, default data/subject11.csv) from the
shipped solution, what ``hzd optimize --robot amber2 --subject S`` does by default.
Usage: ``.venv/bin/python bench/bench_hio.py [--solve] [--iterations N] [--subject CSV]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import load_robot
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.human_inspired import (
    COST_EVALUATIONS,
    FD_STEP,
    HIOProblem,
    HIOSettings,
)
from hzd_cli.model.optimization.multi_domain import DifferenceJacobians
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.stages.optimize import OptimizeConfig
from hzd_cli.stages.optimize_multi_domain import human_start

NAMES = ("p_hip_lin", "theta_sa", "theta_sk", "theta_tor", "theta_nsf", "theta_nsk", "theta_hip")
SHIPPED = Path("robots/amber2/gait_subject_mean.yaml")


def median_evaluation(problem: HIOProblem, x: np.ndarray) -> float:
    """Median time of 5 uncached evaluations near x [s]."""
    times = []
    for k in range(5):
        t0 = time.perf_counter()
        problem.evaluate(x * (1.0 + 1e-9 * (k + 1)))
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def subject_problem(system: HybridSystem, path: Path):
    """(HIO problem of the subject at eps = 10, its ECWF fit, hip offset, domain shares)."""
    subject = read_subject_csv(path)
    gait, p0, shares = human_start(system, subject, NAMES)
    data = HumanOutputs.of_subject(subject, NAMES)
    problem = HIOProblem(system, data, gait, HIOSettings(epsilon=10.0, max_step_time=2.0 * data.duration))
    return problem, gait, p0, shares


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solve", action="store_true", help="also time the solves")
    parser.add_argument("--iterations", type=int, default=COST_EVALUATIONS, help="evaluations of the cost phase")
    parser.add_argument("--subject", type=Path, default=Path("data/subject11.csv"),
                        help="another subject, solved from the shipped solution")
    args = parser.parse_args()
    system = HybridSystem(load_robot("amber2"), "multi_domain")
    spec = load_gait(SHIPPED)
    problem, gait, p0, shares = subject_problem(system, Path("data/subject_mean.csv"))
    x_warm = problem.start_from_gait(spec.gait, spec.initial_state)
    x_human = problem.start_vector(gait, p0, shares[0], problem.data.duration, shares[1])
    eq, ineq = problem.equalities(x_warm), problem.inequalities(x_warm)
    print(f"parameters: {x_warm.size}  equalities: {eq.size}  inequalities: {ineq.size}")
    for exact in (False, True):
        problem.exact = exact
        name = "closed loop" if exact else "Zhao's construction"
        print(f"one evaluation, {name}: {median_evaluation(problem, x_warm) * 1e3:.1f} ms (median of 5)")
    jac = {}
    for workers in (1, 2):
        with DifferenceJacobians(problem, FD_STEP, workers) as jacobians:
            t0 = time.perf_counter()
            jacobians.both(x_warm * (1.0 + 1e-7 * workers))
            jac[workers] = time.perf_counter() - t0
        print(f"one Jacobian of the closed loop ({x_warm.size} evaluations), {workers} worker(s): {jac[workers]:.2f} s")
    print(f"speed-up 1 -> 2 workers: {jac[1] / jac[2]:.2f}x")
    if args.solve:
        other = subject_problem(system, args.subject)[0]
        for label, p, x0, zhao_first, budget in (
                ("the shipped solution (warm start, no cost phase)", problem, x_warm, False, 0),
                ("the human fit", problem, x_human, True, args.iterations),
                (f"the shipped solution for {args.subject.name}", other,
                 other.start_from_gait(spec.gait, spec.initial_state), False, args.iterations)):
            result = p.solve(x0, max_iterations=budget, workers=2, zhao_first=zhao_first,
                             restore_evaluations=OptimizeConfig.restore_evaluations)
            worst = max(result.violated(1e-6).values(), default=0.0)
            print(f"solve from {label}: {result.seconds:.1f} s, {result.iterations} Jacobians, "
                  f"{result.evaluations} evaluations, success {result.success}, largest violation {worst:.3g}, "
                  f"cost {p.cost(x0):.3f} -> {result.cost:.3f}")


if __name__ == "__main__":
    main()
