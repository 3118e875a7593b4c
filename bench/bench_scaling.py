"""How the cost of Zhao's simulation-based SLIP-inspired problem (63) scales with the steps simulated.

It is solved by Levenberg-Marquardt and SQP steps on forward-difference Jacobians, so a solve
costs (Jacobians) x (n + 1) evaluations / (worker speed-up) plus a few trial evaluations per
Jacobian. This measures an evaluation of ATRIAS's problem (2 domains, the shipped gait) with
periodicity over 0, 1 and 4 steps, giving the cost of one simulated step (two domains), and so
that of a Jacobian. (AMBER2's HIO problem, measured here before, is replaced by collocation:
bench/bench_gait_design.py.)

Usage: ``.venv/bin/python bench/bench_scaling.py [--repeats 5]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization import slip_inspired as sio
from hzd_cli.stages.slip_gait import SlipConfig, run_slip

#: Factor on the number of sample intervals of a domain for its per-sample cost (doubling them
#: changed the evaluation by less than the machine's run-to-run noise, measured).
DENSER = 8


def least_times(works: list, points: list[np.ndarray], repeats: int) -> list[float]:
    """Least time [s] of each ``works[c]`` at ``repeats`` points within 1e-9 of ``points[c]`` (no cache
    hits), after one evaluation at the point (its Newton solves then start from a solution, as in a
    solve). The works take turns, so that a change of the machine's speed during the run (up to 1.6x
    over minutes, docs/performance.md) touches all alike."""
    for work, x in zip(works, points):
        work(x)
    times = np.full((repeats, len(works)), np.inf)
    for k in range(repeats):
        for c, (work, x) in enumerate(zip(works, points)):
            t0 = time.perf_counter()
            work(x * (1.0 + 1e-9 * (k + 1)))
            times[k, c] = time.perf_counter() - t0
    return list(times.min(axis=0))


def atrias(repeats: int) -> None:
    """ATRIAS's SLIP-inspired problem: the cost of each simulated step of the periodicity rows."""
    system = HybridSystem(load_robot("atrias"), "multi_domain")
    slip = run_slip(SlipConfig(rate=100.0))
    tr = slip.trajectory
    spec = load_gait(Path("robots/atrias/gait_slip.yaml"))
    gait = system.gait_for(spec.gait)
    problems = {steps: sio.SlipInspiredProblem(system, (tr.t, tr.x, tr.z), slip.gait.model.touchdown_angle, gait,
                                               epsilon=50.0, mu=0.8, steps=steps) for steps in (0, 1, sio.STEPS)}
    problem = problems[sio.STEPS]
    beta = problem.beta(gait, spec.initial_state)
    times = dict(zip(problems, least_times([p.evaluate for p in problems.values()], [beta] * 3, repeats)))
    e, g = problem.equalities(beta), problem.inequalities(beta)
    print(f"ATRIAS SLIP-inspired (2 domains): {beta.size} parameters, {e.size} equality and {g.size} inequality "
          f"rows (periodicity over {sio.STEPS} steps)")
    per_step = (times[sio.STEPS] - times[1]) / (sio.STEPS - 1)
    print(f"  one evaluation: SC1-SC9 (one step) {times[0]:.3f} s, periodicity over 1 step {times[1]:.3f} s, "
          f"over {sio.STEPS} steps {times[sio.STEPS]:.3f} s")
    print(f"  each further simulated step (2 domains): {per_step:.3f} s; a Jacobian on 1 worker ~ (n + 1) x "
          f"{times[sio.STEPS]:.3f} s = {(beta.size + 1) * times[sio.STEPS]:.1f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="evaluations per timing (the least is kept)")
    args = parser.parse_args()
    atrias(max(1, args.repeats // 2))


if __name__ == "__main__":
    main()
