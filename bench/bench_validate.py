"""Cost of a 20-step MuJoCo validation, by part: model building, replay, hzd's reference simulation.

For each gait (by default AMBER2's and ATRIAS's shipped gaits) this times, once each,

* exporting its step (Zhao (43)/(53) or the closed loop's integration),
* building and compiling the MuJoCo copy of the robot,
* the replay of ``--steps`` steps (2 kHz physics, the control law evaluated at every step:
  PD tracking with feed-forward torques, or with ``--controller io`` the human-inspired
  controller on hzd's model),
* hzd's own simulation of as many steps (the reference the steps are compared with),
* hzd's closed loop walking each engine step again from the engine's states at its strike (the
  split of each step's difference into what it inherited, its strike and its flow),

and prints the seconds, the physics steps per second of the replay, and the walk's verdict.
Usage: ``.venv/bin/python bench/bench_validate.py [--steps N] [--controller pd+ff|pd|io] [GAIT ...]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.model.validation.mujoco_model import build_mujoco_robot
from hzd_cli.model.validation.replay import Replay, ReplaySettings
from hzd_cli.model.validation.step_attribution import attribute_steps
from hzd_cli.model.validation.step_figures import hzd_steps
from hzd_cli.model.validation.validation_summary import summarize
from hzd_cli.model.zero_dynamics.reconstruction import integrate_cycle, reconstruct_step

REPO = Path(__file__).resolve().parents[1]
GAITS = [REPO / "robots" / "amber2" / "gait_subject_mean.yaml", REPO / "robots" / "atrias" / "gait_slip.yaml"]
KP, KD = 1000.0, 40.0


def bench_gait(path: Path, steps: int, controller: str = "pd+ff") -> dict[str, float | str]:
    """Seconds of each part of one validation under ``controller``, and its outcome."""
    spec = load_gait(path)
    loop = closed_loop_of(spec)
    x0 = start_state(spec, loop)
    t0 = time.perf_counter()
    trajectory = reconstruct_step(loop, x0, 500.0) if len(loop.system) == 1 else integrate_cycle(loop, x0, 500.0)
    t1 = time.perf_counter()
    kp, kd = (0.0, 0.0) if controller == "io" else (KP, KD)
    engine = build_mujoco_robot(loop.robot, tuple(trajectory.actuators), kp, kd)
    t2 = time.perf_counter()
    record = Replay(engine, loop, trajectory, ReplaySettings(steps, kp, kd, controller)).run(x0)
    t3 = time.perf_counter()
    reference = hzd_steps(loop, x0, steps)
    t4 = time.perf_counter()
    attribution = attribute_steps(loop, record)
    t5 = time.perf_counter()
    summary = summarize(loop.robot, record, reference, loop.robot.torque_limits(tuple(trajectory.actuators)), steps,
                        0.05, attribution)
    verdict = f"{'PASSED' if summary.passed else 'FAILED'}: {summary.walked}/{steps} steps, {summary.outcome}, " \
              f"max |dT|/T {100 * summary.max_time_difference:.2f} %"
    return {"export": t1 - t0, "build": t2 - t1, "replay": t3 - t2, "reference": t4 - t3, "split": t5 - t4,
            "physics_rate": len(record.t) / (t3 - t2), "verdict": verdict}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("gaits", nargs="*", type=Path, default=GAITS, help="gait files (default: AMBER2, ATRIAS)")
    parser.add_argument("--steps", type=int, default=20, help="steps to walk [default: 20]")
    parser.add_argument("--controller", choices=("pd+ff", "pd", "io"), default="pd+ff",
                        help="validation controller [default: pd+ff]")
    args = parser.parse_args()
    print(f"{'gait':<40} {'export [s]':>10} {'build [s]':>9} {'replay [s]':>10} {'hzd ref. [s]':>12} "
          f"{'split [s]':>9} {'steps/s':>8}  verdict")
    for path in args.gaits:
        r = bench_gait(path, args.steps, args.controller)
        print(f"{str(path.relative_to(REPO) if path.is_relative_to(REPO) else path):<40} {r['export']:>10.2f} "
              f"{r['build']:>9.2f} {r['replay']:>10.2f} {r['reference']:>12.2f} {r['split']:>9.2f} "
              f"{r['physics_rate']:>8.0f}  "
              f"{r['verdict']}")


if __name__ == "__main__":
    main()
