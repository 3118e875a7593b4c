"""A multi-domain gait from the human fit alone, as a user runs it, by collocation.

For each subject, in one script on the same machine state: ``hzd optimize --robot R --subject S
--from-scratch --method collocation``, then ``hzd simulate GAIT --steps 10`` on each gait written
(Zhao's HIO, the earlier way, ran 12 min without a gait on AMBER2 and is removed: docs/limits.md). Prints per run: the wall time, the cost (57), the largest |lambda| of the design check,
the stance-knee correlation, the steps simulated, or the error. ``--robot`` takes a shipped name
or a robot YAML (a robot of one's own, with no shipped start). With ``--old-ref REF`` each subject is
designed by the tree of that commit (unpacked by ``git archive``) and then by the working tree, one
after the other, so that both see the machine alike. Usage: ``.venv/bin/python
bench/bench_design_from_fit.py [--robot amber2] [--subjects data/subject_mean.csv ...] [--old-ref REF]``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import tempfile
from pathlib import Path

from bench_gait_design import hzd_json   # the same `hzd ... --json` runner (bench/ is the script's folder)

REPO = Path(__file__).resolve().parents[1]


def unpacked(ref: str, folder: Path) -> Path:
    """The tree of commit ``ref`` in ``folder``/old."""
    tree = folder / "old"
    tree.mkdir()
    archive = subprocess.run(["git", "-C", str(REPO), "archive", ref], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
    return tree


def run(robot: str, subject: str, method: str, folder: Path, tree: Path | None = None) -> str:
    """One design and its 10-step walk, as one line of the table (by the hzd of ``tree``, else this one's)."""
    label = "old" if tree is not None else "new"
    gait = folder / f"{Path(subject).stem}.{label}.h5"
    env = {**os.environ, "PYTHONPATH": str(tree)} if tree is not None else None
    opt, seconds = hzd_json("optimize", "--robot", robot, "--subject", str(Path(subject).resolve()), "--from-scratch",
                            "--method", method, "-o", str(gait), env=env)
    head = f"{Path(subject).stem:<14}{label:<6}{seconds:9.1f}"
    if "error" in opt:
        return f"{head}  {opt['error'][:150]}"
    sim, _ = hzd_json("simulate", str(gait), "--steps", "10", "-o", str(folder / f"{gait.stem}.sim.h5"), env=env)
    walked = sim.get("error", f"{sim.get('steps', '?')} steps")
    knee = opt.get("correlations", {}).get("theta_sk", float("nan"))
    return f"{head}{opt['cost']:10.4f}{opt.get('max_eigenvalue', float('nan')):10.4f}{knee:8.3f}  {walked}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="amber2")
    parser.add_argument("--subjects", nargs="+", default=["data/subject_mean.csv"])
    parser.add_argument("--old-ref", help="also design each subject by this commit's tree, just before")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-design-from-fit-"))
    old = unpacked(args.old_ref, folder) if args.old_ref else None
    print(f"{'subject':<14}{'tree':<6}{'wall [s]':>9}{'cost':>10}{'|lambda|':>10}{'knee r':>8}  10-step walk")
    for subject in args.subjects:
        if old is not None:
            print(run(args.robot, subject, "collocation", folder, old), flush=True)
        print(run(args.robot, subject, "collocation", folder), flush=True)


if __name__ == "__main__":
    main()
