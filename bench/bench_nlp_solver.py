"""IPOPT (through hzd_cli.model.optimization.ipopt_solver) against scipy's trust-constr on one collocation problem.

The problem is the tests' pendulum swing-up (tests/support/nlp_problems.py): trapezoidal collocation
with ``--nodes`` nodes (1667: 5001 variables, 4999 rows: 3332 defects and 1667 two-sided power
limits). For IPOPT this prints, per configuration, the wall and CPU time, iterations, problem
evaluations, and where the wall time went: inside the problem's numpy methods, in the
adapter's callbacks around them (buffers, cache, checks), in the progress callback, and in
casadi + IPOPT (the rest), and first the setup time alone. For trust-constr (same derivatives, Hessians by its BFGS, the
Jacobian as a scipy CSR matrix) it prints iterations, time and the final objective, stopped at
``--scipy-seconds`` if not converged.
Usage: ``.venv/bin/python bench/bench_nlp_solver.py [--nodes N] [--scipy-seconds S] [--no-scipy]``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.optimize import Bounds, NonlinearConstraint, minimize

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the tests' problems

from hzd_cli.model.optimization import ipopt_solver  # noqa: E402
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions, solve  # noqa: E402
from hzd_cli.model.optimization.sparse_nlp import bound_violations  # noqa: E402
from tests.support.nlp_problems import PendulumSwingUp  # noqa: E402


def timed_progress() -> list[float]:
    """Wrap the progress callback with a timer; returns the list its seconds accumulate in."""
    spent = [0.0]
    original = ipopt_solver._Progress.eval_buffer

    def eval_buffer(self, arg, res):  # noqa: ANN001 - casadi's signature
        start = time.perf_counter()
        try:
            return original(self, arg, res)
        finally:
            spent[0] += time.perf_counter() - start

    ipopt_solver._Progress.eval_buffer = eval_buffer
    return spent


def run_ipopt(nlp: PendulumSwingUp, label: str, options: IpoptOptions, progress: list[float]) -> None:
    """Solve once and print one block of numbers."""
    progress[0] = 0.0
    cpu = time.process_time()
    result = solve(nlp, options)
    cpu = time.process_time() - cpu
    wall = result.wall_seconds
    glue = result.callback_seconds - result.problem_seconds
    rest = wall - result.callback_seconds - progress[0]
    print(f"\nIPOPT {label}")
    print(f"  status {result.status}, {result.iterations} iterations, f = {result.f:.10g}, "
          f"largest violation {result.max_violation:.1e}")
    print(f"  wall {wall:.2f} s (CPU {cpu:.2f} s), {1e3 * wall / max(result.iterations, 1):.1f} ms per iteration")
    print("  evaluations " + ", ".join(f"{name} {count}" for name, count in result.evaluations.items()))
    print(f"  problem numpy   {result.problem_seconds:7.3f} s  {100 * result.problem_seconds / wall:5.1f} %")
    print(f"  adapter glue    {glue:7.3f} s  {100 * glue / wall:5.1f} %")
    print(f"  progress        {progress[0]:7.3f} s  {100 * progress[0] / wall:5.1f} %  "
          f"(every {options.progress_every or '-'} iterations)")
    print(f"  casadi + IPOPT  {rest:7.3f} s  {100 * rest / wall:5.1f} %")


def run_trust_constr(nlp: PendulumSwingUp, seconds: float) -> None:
    """scipy.optimize.minimize(method='trust-constr') on the same problem and derivatives."""
    rows, cols = nlp.jacobian_structure()
    constraint = NonlinearConstraint(
        nlp.constraints, nlp.lbg, nlp.ubg,
        jac=lambda x: sp.csr_matrix((nlp.jacobian_values(x), (rows, cols)), shape=(nlp.m, nlp.n)))
    start = time.perf_counter()
    cpu = time.process_time()
    stopped = []

    def callback(x: np.ndarray, state: object) -> bool:
        if time.perf_counter() - start > seconds:
            stopped.append(True)
            return True
        return False

    result = minimize(nlp.objective, nlp.x0, jac=nlp.gradient, method="trust-constr",
                      bounds=Bounds(nlp.lbx, nlp.ubx), constraints=[constraint], callback=callback,
                      options={"maxiter": 100000, "gtol": 1e-8, "xtol": 1e-12})
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    violation = max(bound_violations(nlp.constraints(result.x), nlp.lbg, nlp.ubg).max(),
                    bound_violations(result.x, nlp.lbx, nlp.ubx).max())
    print("\nscipy trust-constr (BFGS Hessians, sparse Jacobian)")
    print(f"  status {result.status}: {result.message}" + (f" (stopped at {seconds:.0f} s)" if stopped else ""))
    print(f"  {result.nit} iterations, f = {result.fun:.10g}, largest violation {violation:.1e}, "
          f"optimality {result.optimality:.1e}")
    print(f"  wall {wall:.2f} s (CPU {cpu:.2f} s), evaluations f {result.nfev}, g {result.constr_nfev[0]}, "
          f"J {result.constr_njev[0]}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nodes", type=int, default=1667)
    parser.add_argument("--scipy-seconds", type=float, default=600.0)
    parser.add_argument("--no-scipy", action="store_true")
    args = parser.parse_args()
    nlp = PendulumSwingUp(args.nodes, torque=6.0, power=20.0)
    print(f"pendulum swing-up, {args.nodes} nodes: n = {nlp.n}, m = {nlp.m}, "
          f"Jacobian nonzeros {nlp.jacobian_structure()[0].size}; load average {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores")
    progress = timed_progress()
    setup = solve(nlp, IpoptOptions(progress_every=0, max_iter=0))
    print(f"setup (casadi functions, IPOPT initialization, one evaluation; max_iter 0): {setup.wall_seconds:.3f} s")
    run_ipopt(nlp, "mumps, monotone mu (defaults), progress every 10", IpoptOptions(), progress)
    run_ipopt(nlp, "mumps, monotone mu, progress every iteration", IpoptOptions(progress_every=1), progress)
    run_ipopt(nlp, "mumps, monotone mu, no progress callback", IpoptOptions(progress_every=0), progress)
    run_ipopt(nlp, "mumps, adaptive mu", IpoptOptions(mu_strategy="adaptive"), progress)
    run_ipopt(nlp, "spral, monotone mu", IpoptOptions(linear_solver="spral"), progress)
    if not args.no_scipy:
        run_trust_constr(nlp, args.scipy_seconds)


if __name__ == "__main__":
    main()
