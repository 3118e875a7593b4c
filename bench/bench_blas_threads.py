"""hzd commands with the BLAS and OpenMP libraries on one thread per process against their default.

numpy's OpenBLAS and the one casadi bundles for MUMPS start a thread per core by default (and
casadi's libgomp likewise); IPOPT's linear algebra on our gaits is small. Each command runs in
turn under both settings, round after round, in one script (the machine's speed drifts), and the
wall, user and system seconds are printed with the cost, so both the speed and whether the result
moved show. Usage: ``.venv/bin/python bench/bench_blas_threads.py [--rounds 2] [--threads 1]
[--case NAME ...]``; the settings compared are the inherited environment ("default") and
OPENBLAS_NUM_THREADS = OMP_NUM_THREADS = ``--threads``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
HZD = [sys.executable, "-c", "from hzd_cli.cli.main import main; main()"]
#: What users run, each well-conditioned (a warm start or a closed-form problem), so that a cost
#: that moves is the threads' rounding and not a different basin.
CASES = {
    "amber2": ["optimize", "--robot", "amber2"],
    "bolt": ["optimize", "--robot", "bolt", "--subject", "data/subject1.csv"],
    "kneed-under": ["optimize", "--subject", "data/subject1.csv", "--actuation", "under"],
    "kneed-full": ["optimize", "--subject", "data/subject1.csv"],
}
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")


def environment(threads: int | None) -> dict[str, str]:
    """The inherited environment, with the thread variables removed (None) or set to ``threads``."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    if threads is not None:
        env.update({k: str(threads) for k in THREAD_VARIABLES})
    return env


def timed(args: list[str], env: dict[str, str], output: Path) -> tuple[str, float, float, float]:
    """One command with ``--json -o output``: its cost (or error), wall, user and system seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run([*HZD, *args, "-o", str(output), "--json"], capture_output=True, text=True, env=env,
                          cwd=REPO)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        outcome = "error: " + (done.stderr or done.stdout).strip().splitlines()[-1][:60]
    else:
        outcome = f"{json.loads(done.stdout)['cost']:.6f}"
    return outcome, wall, after.ru_utime - before.ru_utime, after.ru_stime - before.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--case", nargs="+", choices=sorted(CASES), default=list(CASES))
    options = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-blas-threads-"))
    settings = {"default": environment(None), f"{options.threads} thread": environment(options.threads)}
    print(f"{'case':<12}{'threads':<10}{'round':>6}{'wall [s]':>10}{'user [s]':>10}{'sys [s]':>9}  cost")
    walls: dict[tuple[str, str], list[float]] = {}
    for case in options.case:
        for round_ in range(options.rounds):
            for label, env in settings.items():
                outcome, wall, user, system = timed(CASES[case], env, folder / f"{case}.{round_}.h5")
                walls.setdefault((case, label), []).append(wall)
                print(f"{case:<12}{label:<10}{round_ + 1:>6}{wall:10.1f}{user:10.1f}{system:9.1f}  {outcome}",
                      flush=True)
    labels = list(settings)
    for case in options.case:
        old, new = (min(walls[case, label]) for label in labels)
        print(f"{case}: least wall {old:.1f} s ({labels[0]}) against {new:.1f} s ({labels[1]}): {old / new:.2f}x")


if __name__ == "__main__":
    main()
