"""Benchmark of the SLIP-inspired optimization of ATRIAS (Zhao Appendix B).

Runs :func:`optimize_slip_inspired` from the kinematic SLIP-like start (Levenberg-Marquardt on
SC1-SC9, then with periodicity over ``STEPS`` steps, then ``--cost-evaluations`` of the cost
(59) on the constraints by the composite-step SQP) and prints the wall time, the numbers of
parameters and constraints, the evaluations, the time per evaluation (with and without the
periodicity steps), the constraint violation by group and the largest residuals; saves beta*
as .npy.

    .venv/bin/python bench/bench_slip_inspired.py [--evaluations N] [--cost-evaluations N] [--workers W]
                                                  [--start BETA.npy] [--save OUT.npy]

Rebuild the gait from a saved beta: ``SlipInspiredProblem(...).evaluate(beta)`` (``.gait``,
``.x_minus``) with the problem built as below (the template gait is the kinematic start's).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization import slip_inspired as so
from hzd_cli.stages.slip_gait import SlipConfig, run_slip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evaluations", type=int, default=150, help="evaluation limit of each constraint phase")
    parser.add_argument("--cost-evaluations", type=int, default=0, help="evaluation limit of the cost phase")
    parser.add_argument("--workers", type=int, default=2, help="processes for the difference Jacobians")
    parser.add_argument("--start", default=None, help="continue from a saved beta (.npy)")
    parser.add_argument("--save", default="out/bench/beta_slip_inspired.npy", help="where beta* is saved")
    args = parser.parse_args()
    system = HybridSystem(load_robot("atrias"), "multi_domain")
    slip = run_slip(SlipConfig(rate=100.0))
    tr = slip.trajectory
    reference = (tr.t, tr.x, tr.z)
    start = so.kinematic_start(system, (tr.t, tr.x, tr.z, tr.liftoff_time), slip.gait.step_length)
    problem = so.SlipInspiredProblem(system, reference, slip.gait.model.touchdown_angle, start[0], epsilon=100.0,
                                     mu=0.8)
    beta = problem.beta(*start) if args.start is None else np.load(args.start)
    zhao = so.SlipInspiredProblem(system, reference, slip.gait.model.touchdown_angle, start[0], epsilon=100.0,
                                  mu=0.8, steps=0)
    t0 = time.perf_counter()
    zhao._evaluate(beta)
    one_step = time.perf_counter() - t0
    t0 = time.perf_counter()
    ev = problem._evaluate(beta)
    per_eval = time.perf_counter() - t0
    result = so.optimize_slip_inspired(system, reference, slip.gait.model.touchdown_angle,
                                       start if args.start is None else beta, template=start[0],
                                       restore_evaluations=args.evaluations, cost_evaluations=args.cost_evaluations,
                                       workers=args.workers)
    beta_star = np.concatenate([problem.template.with_vector(result.gait.vector()).vector(),
                                [result.extras[f"theta_z[{k}]"] for k in so.ZD_POSITIONS],
                                [result.extras[f"theta_z_dot[{k}]"] for k in so.ZD_RATES]])
    Path(args.save).parent.mkdir(parents=True, exist_ok=True)
    np.save(args.save, beta_star)
    print(f"start: {'the kinematic SLIP-like start' if args.start is None else args.start}")
    print(f"parameters: {beta.size}  equalities: {len(ev.eq_names)}  inequalities: {len(ev.ineq_names)}")
    print(f"one evaluation: SC1-SC9 (one simulated step + forces) {one_step:.3f} s, with periodicity over "
          f"{so.STEPS} steps {per_eval:.3f} s")
    print(f"optimization: {result.seconds:.1f} s, {result.iterations} Jacobians, {result.evaluations} evaluations, "
          f"{args.workers} workers")
    print(f"success {result.success}: {result.message}")
    print(f"cost (59) {result.cost:.6g} m^2 over {tr.t.size} SLIP samples, max |eq| {result.max_equality:.2e}, "
          f"worst margin {result.worst_inequality:.3g}")
    print(f"v_hip {result.gait.v_hip:.4f} m/s, tau offset {result.gait.tau_offset:.4f} m, "
          f"step time {result.curves['step_t'][-1]:.4f} s (SLIP {tr.step_time:.4f} s)")
    print("max |eq| by group:", {g: f"{max(v for k, v in result.equalities.items() if k.startswith(g)):.1e}"
                                 for g in ("SC1", "SC3", "SC4", "SC7", "SC9", "periodic")})
    print(f"phases: {result.message}")
    print("largest residuals:", {k: f"{v:.2e}" for k, v in sorted(result.violated(0.0).items(),
                                                                  key=lambda kv: -kv[1])[:6]})
    print(f"beta* saved to {args.save}")


if __name__ == "__main__":
    main()
