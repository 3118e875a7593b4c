"""Cost of AMBER2's HIO problem (Zhao Appendix A): one evaluation, one Jacobian, a solve.

From the shipped default start (the ECWF fit of data/subject11.csv, the subject whose leg
length equals AMBER2's, with the human hip offset and the heel-lift and foot-flat shares) this prints the numbers of parameters and constraints, the time of one
evaluation of every constraint (points of PZ in v+ and v^i, the closed-form zero dynamics of
v-, both impacts, the path samples), of one forward-difference Jacobian with 1 and 2 worker
processes (and their ratio), and, with ``--solve``, of the full solve (restoration + SLSQP)
with its outcome. Usage: ``.venv/bin/python bench/bench_hio.py [--solve] [--iterations N]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.human_inspired_optimization import FD_STEP, HIOProblem, HIOSettings
from hzd_cli.model.human_outputs import HumanOutputs
from hzd_cli.model.hybrid_system import HybridSystem
from hzd_cli.model.multi_domain_gait import DifferenceJacobians
from hzd_cli.model.robot_library import load_robot
from hzd_cli.stages.optimize_multi_domain import human_start

NAMES = ("p_hip_lin", "theta_sa", "theta_sk", "theta_tor", "theta_nsf", "theta_nsk", "theta_hip")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solve", action="store_true", help="also time the whole solve")
    parser.add_argument("--iterations", type=int, default=80)
    args = parser.parse_args()
    subject = read_subject_csv(Path("data/subject11.csv"))
    system = HybridSystem(load_robot("amber2"), "multi_domain")
    gait, p0, shares = human_start(system, subject, NAMES)
    data = HumanOutputs.of_subject(subject, NAMES)
    problem = HIOProblem(system, data, gait, HIOSettings())
    x0 = problem.start_vector(gait, p0, shares[0], data.duration, shares[1])
    eq, ineq = problem.equalities(x0), problem.inequalities(x0)
    print(f"parameters: {x0.size}  equalities: {eq.size}  inequalities: {ineq.size}")
    times = []
    for k in range(5):
        x = x0 * (1.0 + 1e-7 * (k + 1))
        t0 = time.perf_counter()
        problem.evaluate(x)
        times.append(time.perf_counter() - t0)
    print(f"one evaluation: {np.median(times) * 1e3:.1f} ms (median of 5)")
    jac = {}
    for workers in (1, 2):
        with DifferenceJacobians(problem, FD_STEP, workers) as jacobians:
            x = x0 * (1.0 + 1e-6 * workers)
            t0 = time.perf_counter()
            jacobians.both(x)
            jac[workers] = time.perf_counter() - t0
        print(f"one Jacobian ({x0.size} evaluations), {workers} worker(s): {jac[workers]:.2f} s")
    print(f"speed-up 1 -> 2 workers: {jac[1] / jac[2]:.2f}x")
    if args.solve:
        result = problem.solve(x0, max_iterations=args.iterations, workers=2)
        worst = max(result.violated(1e-6).values(), default=0.0)
        print(f"solve: {result.seconds:.1f} s, {result.evaluations} evaluations, success {result.success}, "
              f"largest violation {worst:.3g}, cost {result.cost:.3f}")


if __name__ == "__main__":
    main()
