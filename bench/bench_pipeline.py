"""Speed of the single-domain pipeline against the papers' and the product's targets.

Times, on this machine (median of repeats where cheap):

* ``fit``: all seven of Jiang's candidate outputs of one subject (target < 1 s);
* ``optimize (full, 1 start)`` and ``(full, 3 starts)``: Ames Theorem 1 (target < 1 s;
  Ames Sect. 6: about 10 s; the naive baseline of the product guide: 16.5 s);
* ``optimize (under)``: the under-actuated ankle with the default 3 starts, as users run it (issue 17's
  target < 5 s; Ames: about 12 min);
* ``simulate 10 steps`` and ``stability`` (target < 2 s; naive baseline: about 4 min for
  both together).

Usage: ``.venv/bin/python bench/bench_pipeline.py [--subject data/subject1.csv] [--skip-under]``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.outputs.definitions import JIANG_CANDIDATES
from hzd_cli.stages.fit import fit_subject
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.stability import StabilityConfig, run_stability


def timed(work, repeats: int = 1) -> tuple[float, object]:
    """Median wall-clock time [s] of ``repeats`` calls and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - start)
    return sorted(times)[len(times) // 2], result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subject", type=Path, default=Path("data/subject1.csv"))
    parser.add_argument("--skip-under", action="store_true", help="skip the under-actuated optimization")
    args = parser.parse_args()
    subject = read_subject_csv(args.subject)
    tmp = Path(tempfile.mkdtemp())
    rows = []
    t, _ = timed(lambda: fit_subject(subject, JIANG_CANDIDATES, "cwf"), repeats=5)
    rows.append(("fit: 7 outputs, CWF", t, 1.0, None))
    t, _ = timed(lambda: fit_subject(subject, JIANG_CANDIDATES, "ecwf"), repeats=3)
    rows.append(("fit: 7 outputs, ECWF", t, None, None))
    gait = tmp / "gait.h5"
    t, _ = timed(lambda: run_optimize(OptimizeConfig(subject=args.subject, starts=1, output=gait)), repeats=3)
    rows.append(("optimize: full actuation, 1 start", t, 1.0, 16.5))
    t, _ = timed(lambda: run_optimize(OptimizeConfig(subject=args.subject, starts=3, output=gait)))
    rows.append(("optimize: full actuation, 3 starts (default)", t, None, 16.5))
    t, _ = timed(lambda: run_simulate(SimulateConfig(gait=gait, steps=10, output=tmp / "sim.h5")))
    rows.append(("simulate: 10 steps, recorded and checked", t, None, None))
    t, _ = timed(lambda: run_stability(StabilityConfig(gait=gait, verify=False, output=tmp / "st.h5")))
    rows.append(("stability: Newton + Jacobian (no check run)", t, 2.0, 240.0))
    if not args.skip_under:
        t, _ = timed(lambda: run_optimize(OptimizeConfig(subject=args.subject, actuation="under",
                                                         output=tmp / "under.h5")))
        rows.append(("optimize: under-actuated, 3 starts (default)", t, 5.0, 720.0))
    print(f"{'task':<46}{'time [s]':>10}{'target [s]':>12}{'ratio':>8}{'reference [s]':>15}{'speed-up':>10}")
    for name, t, target, reference in rows:
        ratio = f"{t / target:8.2f}" if target else f"{'':>8}"
        speedup = f"{reference / t:10.1f}" if reference else f"{'':>10}"
        print(f"{name:<46}{t:10.3f}{(target or float('nan')):12.1f}{ratio}{(reference or float('nan')):15.1f}{speedup}")
    print("reference: the naive baseline of the product guide (16.5 s full optimization, ~4 min for 10 steps plus one"
          " Poincare Jacobian, ~10 min under-actuated) or Ames 2011 (10 s, 12 min).")


if __name__ == "__main__":
    main()
