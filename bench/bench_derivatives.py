"""Cost of one collocation node with exact first derivatives, against the plain values.

For AMBER2 and ATRIAS, per domain of the robot's multi-domain cycle, at the guard-seed
configuration with random velocity and acceleration, this times one node of a direct-
collocation NLP:

* exact: ``MotionKinematics(q, v, a)``, every output of the domain plus the gait's
  velocity-modulating output as Taylor jets, ``contact_terms`` of the domain's contacts and
  ``dynamics_residual`` with all its derivatives;
* plain: ``RobotKinematics(q, v)``, the same outputs as Jets, ``contact_constraints`` and
  the residual's value (pin.rnea, the passive forces and Jc^T lam).

Both run side by side in one process, batch after batch alternating, and the median over
batches of the time per node is printed in microseconds with their ratio.
Usage: ``.venv/bin/python bench/bench_derivatives.py [--batches N] [--calls N]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np
import pinocchio as pin
import yaml

from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.dynamics.residuals import dynamics_residual
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.motion_kinematics import MotionKinematics


def exact_node(robot, names, contacts, B, q, v, a, u, lam) -> None:
    kin = MotionKinematics(robot, q, v, a)
    for name in names:
        output(name)(kin)
    kin.contact_terms(contacts)
    dynamics_residual(robot, q, v, a, u, lam, contacts, B)


def plain_node(robot, names, contacts, B, q, v, a, u, lam) -> None:
    kin = RobotKinematics(robot, q, v)
    for name in names:
        output(name)(kin)
    J, _, _, _ = contact_constraints(kin, contacts)
    passive = robot.passive_forces(q, v)
    tau = pin.rnea(robot.model, robot.dynamics_data, q, v, a) - (0.0 if passive is None else passive)
    _ = tau - B @ u - J.T @ lam


def side_by_side(calls: dict[str, Callable[[], None]], batches: int, per_batch: int) -> dict[str, float]:
    """Median over batches of the time per call [s] of each callable, alternating within each batch."""
    times: dict[str, list[float]] = {k: [] for k in calls}
    for call in calls.values():
        call()   # warm-up (builds the chain-base model and caches)
    for _ in range(batches):
        for key, call in calls.items():
            start = time.perf_counter()
            for _ in range(per_batch):
                call()
            times[key].append((time.perf_counter() - start) / per_batch)
    return {k: float(np.median(t)) for k, t in times.items()}


def velocity_output(robot) -> str:
    """The velocity-modulating output of the robot's shipped gait."""
    return yaml.safe_load(robot.description.start.read_text())["velocity_output"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batches", type=int, default=20, help="number of timed batches (median taken)")
    parser.add_argument("--calls", type=int, default=100, help="nodes per batch")
    args = parser.parse_args()
    print(f"median of {args.batches} batches x {args.calls} nodes; time per node")
    print(f"{'robot':<8} {'domain':<16} {'nv':>3} {'k':>3} {'outputs':>7} {'exact [us]':>11} {'plain [us]':>11} "
          f"{'ratio':>6}")
    for name in ("amber2", "atrias"):
        robot = load_robot(name)
        rng = np.random.default_rng(0)
        q = robot.configuration(robot.description.guard_seed)
        v, a = rng.normal(scale=0.3, size=robot.nv), rng.normal(size=robot.nv)
        for domain in HybridSystem(robot, "multi_domain").domains:
            names = (velocity_output(robot), *domain.spec.outputs)
            k = contact_constraints(RobotKinematics(robot, q, v), domain.contacts)[2].size   # closures + contacts
            u, lam = rng.normal(size=domain.B.shape[1]), rng.normal(size=k)
            node = (robot, names, domain.contacts, domain.B, q, v, a, u, lam)
            t = side_by_side({"exact": lambda: exact_node(*node), "plain": lambda: plain_node(*node)},
                             args.batches, args.calls)
            print(f"{name:<8} {domain.name:<16} {robot.nv:>3} {k:>3} {len(names):>7} {t['exact'] * 1e6:>11.1f} "
                  f"{t['plain'] * 1e6:>11.1f} {t['exact'] / t['plain']:>6.2f}")


if __name__ == "__main__":
    main()
