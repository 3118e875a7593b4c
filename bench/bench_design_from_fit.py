"""A multi-domain gait from the human fit alone, as a user runs it, by collocation.

For each subject, in one script on the same machine state: ``hzd optimize --robot R --subject S
--from-scratch --method collocation``, then ``hzd simulate GAIT --steps 10`` on each gait written
(Zhao's HIO, the earlier way, ran 12 min without a gait on AMBER2 and is removed: docs/limits.md). Prints per run: the wall time, the cost (57), the largest |lambda| of the design check,
the stance-knee correlation, the steps simulated, or the error. ``--robot`` takes a shipped name
or a robot YAML (a robot of one's own, with no shipped start). Usage: ``.venv/bin/python
bench/bench_design_from_fit.py [--robot amber2] [--subjects data/subject_mean.csv ...]``.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from bench_gait_design import hzd_json   # the same `hzd ... --json` runner (bench/ is the script's folder)


def run(robot: str, subject: str, method: str, folder: Path) -> str:
    """One design and its 10-step walk, as one line of the table."""
    gait = folder / f"{Path(subject).stem}.{method}.h5"
    opt, seconds = hzd_json("optimize", "--robot", robot, "--subject", subject, "--from-scratch", "--method", method,
                            "-o", str(gait))
    head = f"{Path(subject).stem:<14}{method:<13}{seconds:9.1f}"
    if "error" in opt:
        return f"{head}  {opt['error'][:150]}"
    sim, _ = hzd_json("simulate", str(gait), "--steps", "10", "-o", str(folder / f"{gait.stem}.sim.h5"))
    walked = sim.get("error", f"{sim.get('steps', '?')} steps")
    knee = opt.get("correlations", {}).get("theta_sk", float("nan"))
    return f"{head}{opt['cost']:10.4f}{opt.get('max_eigenvalue', float('nan')):10.4f}{knee:8.3f}  {walked}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="amber2")
    parser.add_argument("--subjects", nargs="+", default=["data/subject_mean.csv"])
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-design-from-fit-"))
    print(f"{'subject':<14}{'method':<13}{'wall [s]':>9}{'cost':>10}{'|lambda|':>10}{'knee r':>8}  10-step walk")
    for subject in args.subjects:
        print(run(args.robot, subject, "collocation", folder), flush=True)


if __name__ == "__main__":
    main()
