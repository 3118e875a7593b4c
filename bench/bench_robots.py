"""Cost of the model layer per shipped robot: one constrained-dynamics evaluation, one impact.

For each robot (the kneed biped with Ames's subject S1, AMBER2, ATRIAS, Bolt) this times, at
the robot's guard-seed configuration with a nonzero velocity,

* ``constrained_dynamics`` of the last (pre-impact) domain of its cycle, including building
  the :class:`RobotKinematics` it needs, and
* ``plastic_impact`` onto the contacts held after that domain's impact,

as the median over batches of the time per call, and prints a table in microseconds with the
ratio to the kneed biped. Usage: ``.venv/bin/python bench/bench_robots.py [--batches N] [--calls N]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.contact_dynamics import constrained_dynamics
from hzd_cli.model.dynamics.hybrid_system import HybridSystem, swap_role
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot

#: (robot, domain cycle, kneed-biped parameters or None).
ROBOTS = [("kneed_biped", "full", "ames_s1"), ("amber2", "multi_domain", None), ("atrias", "multi_domain", None),
          ("bolt", "under", None)]


def median_call_time(call: Callable[[], object], batches: int, calls: int) -> float:
    """Median over ``batches`` of the mean time of ``calls`` consecutive calls [s]."""
    call()  # warm-up
    times = []
    for _ in range(batches):
        start = time.perf_counter()
        for _ in range(calls):
            call()
        times.append((time.perf_counter() - start) / calls)
    return float(np.median(times))


def bench_robot(robot: Robot, variant: str, batches: int, calls: int) -> tuple[float, float]:
    """(dynamics, impact) median times [s] of one robot."""
    system = HybridSystem(robot, variant)
    last = system.domains[-1]
    held = tuple(swap_role(c) if last.spec.relabel else c for c in system.domains[0].contacts)
    q = robot.configuration(robot.description.guard_seed)
    v = np.random.default_rng(0).normal(scale=0.3, size=robot.nv)
    dynamics = median_call_time(lambda: constrained_dynamics(RobotKinematics(robot, q, v), last.contacts, last.B),
                                batches, calls)
    impact = median_call_time(lambda: plastic_impact(robot, q, v, held), batches, calls)
    return dynamics, impact


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batches", type=int, default=30, help="number of timed batches (median taken)")
    parser.add_argument("--calls", type=int, default=200, help="calls per batch")
    args = parser.parse_args()
    rows = []
    for name, variant, params in ROBOTS:
        robot = load_robot(name, published_parameters(params) if params else None)
        rows.append((name, robot.nv, *bench_robot(robot, variant, args.batches, args.calls)))
    ref_dyn, ref_imp = rows[0][2], rows[0][3]
    print(f"median of {args.batches} batches x {args.calls} calls")
    print(f"{'robot':<12} {'nv':>3} {'dynamics [us]':>14} {'x kneed':>8} {'impact [us]':>12} {'x kneed':>8}")
    for name, nv, dyn, imp in rows:
        print(f"{name:<12} {nv:>3} {dyn * 1e6:>14.1f} {dyn / ref_dyn:>8.2f} {imp * 1e6:>12.1f} {imp / ref_imp:>8.2f}")


if __name__ == "__main__":
    main()
