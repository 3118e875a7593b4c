"""How a robot's collocation design (default AMBER2, its reference subject) depends on its start at rounding level.

For each seed the stage's starting vector of the NLP is multiplied by 1 + ``--scale`` N(0, 1)
(1e-13 by default: a rounding-level change, such as another BLAS or an equal rewrite of a row
gives); seed 0 leaves it as it is. Each run is ``hzd optimize --robot R --from-scratch [--subject
S]`` (from the human fit) or, with ``--start``, the same from a gait (e.g. the robot YAML's design), in a
child process of its own, two at a time on the two cores. Printed per seed: the cost (57) of the
written design or the error, IPOPT's iterations and the wall time. A well-conditioned design gives
the same cost for every seed.
Usage: ``.venv/bin/python bench/bench_start_sensitivity.py [--robot amber2] [--subject S] [--seeds 0,1,2,3]
[--scale 1e-13] [--start robots/amber2/design_subject_mean.yaml]``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def child(robot: str, subject: str | None, seed: int, scale: float, start: str | None, out: Path) -> None:
    """One design with the perturbed start; prints a JSON line."""
    import logging

    import numpy as np

    import hzd_cli.model.optimization.collocation.transcription as transcription
    from hzd_cli.stages.optimize import OptimizeConfig, run_optimize

    logging.disable(logging.WARNING)
    unperturbed = transcription.guess_vector

    def perturbed(*args, **kwargs):
        z = unperturbed(*args, **kwargs)
        return z if seed == 0 else z * (1.0 + scale * np.random.default_rng(seed).standard_normal(z.size))

    transcription.guess_vector = perturbed
    begin = time.perf_counter()
    try:
        result = run_optimize(OptimizeConfig(robot=robot, subject=Path(subject) if subject else None,
                                             start=Path(start) if start else None, from_scratch=start is None,
                                             output=out))
        line = {"cost": result.design.cost, "iterations": result.design.iterations, "status": result.design.status}
    except Exception as error:                       # the stage's refusal is a result here
        line = {"error": str(error).splitlines()[0][:160]}
    print(json.dumps({**line, "seconds": time.perf_counter() - begin}))


def run(args: argparse.Namespace, seed: int, work: Path) -> dict:
    command = [sys.executable, __file__, "--child", str(seed), "--robot", args.robot, "--scale", str(args.scale),
               "--out", str(work / f"{seed}.h5")]
    command += (["--start", args.start] if args.start else []) + (["--subject", args.subject] if args.subject else [])
    proc = subprocess.run(command, cwd=REPO, capture_output=True, text=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="amber2")
    parser.add_argument("--subject")
    parser.add_argument("--seeds", default="0,1,2,3")
    parser.add_argument("--scale", type=float, default=1e-13)
    parser.add_argument("--start")
    parser.add_argument("--child", type=int)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    if args.child is not None:
        child(args.robot, args.subject, args.child, args.scale, args.start, args.out)
        return
    seeds = [int(s) for s in args.seeds.split(",")]
    work = Path(tempfile.mkdtemp())
    with ThreadPoolExecutor(2) as pool:
        lines = list(pool.map(lambda s: run(args, s, work), seeds))
    print(f"{args.robot}, {args.subject or 'its reference subject'}; start: {args.start or 'the human fit'}; "
          f"perturbation scale {args.scale:g}")
    for seed, line in zip(seeds, lines):
        outcome = (f"cost {line['cost']:.4f}, {line['iterations']} iterations" if "cost" in line
                   else f"refused: {line['error']}")
        print(f"seed {seed}: {outcome}, {line['seconds']:.1f} s")


if __name__ == "__main__":
    main()
