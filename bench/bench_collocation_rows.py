"""One evaluation of the collocation NLP (rows, Jacobian, cost, gradient) at a commit against the working tree's.

For each robot (default AMBER2 and Bolt, the robot YAML's reference subject, the default mesh), this
builds the transcription of ``hzd optimize --robot R`` at the human fit's start, as the stage does,
and times one evaluation as IPOPT asks for it per iteration: constraints, Jacobian values, cost and
gradient at a new point (the start moved by 1e-9 per call, so no cache answers). ``--old-ref`` is
unpacked with ``git archive`` into a temporary directory; a child process in each tree builds its
transcription once, then the two time ``--calls`` evaluations in turn, round after round, so that
both see the machine alike (its speed drifts by up to 1.6x over minutes). Printed per robot: the
least over rounds of the milliseconds per evaluation, the ratio old/new, and the largest
difference between the two trees' constraint vectors and Jacobian values (the change must not
change them).
Usage: ``.venv/bin/python bench/bench_collocation_rows.py --old-ref REF [--robots amber2,bolt]
[--rounds 9] [--calls 10]``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def child(robot_name: str, calls: int, out: Path) -> None:
    """For every line on stdin, time ``calls`` evaluations in this tree and print the milliseconds per
    evaluation; at the end save the last one's rows and Jacobian to ``out``."""
    import logging
    from dataclasses import replace

    import numpy as np

    from hzd_cli.io.robot_library import RobotChoice
    from hzd_cli.model.dynamics.hybrid_system import HybridSystem
    from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
    from hzd_cli.stages import optimize_collocation as oc
    from hzd_cli.stages.optimize import OptimizeConfig, with_reference_subject, with_robot_options

    logging.disable(logging.WARNING)
    config = OptimizeConfig(robot=robot_name)
    robot = RobotChoice.resolve(config.robot, None, None, None).build()
    system = HybridSystem(robot, list(robot.description.hybrid)[0])
    config = with_reference_subject(with_robot_options(replace(config, actuation=system.variant),
                                                       robot.description), robot.description)
    reference = oc.reference_of(config, system)
    settings = oc.settings_of(config, system, reference)
    template = reference.template(system)
    guess = reference.scratch(system, template, settings.fractions_of(system))
    nlp = GaitTranscription(system, template, settings, reference.cost, guess)

    def evaluate(k: int) -> tuple[np.ndarray, np.ndarray]:
        x = nlp.x0 + 1e-9 * k
        g, jac = nlp.constraints(x), nlp.jacobian_values(x)
        nlp.objective(x), nlp.gradient(x)
        return g, jac

    g, jac = evaluate(0)
    print(json.dumps({"n": nlp.n, "m": nlp.m, "nnz": int(jac.size)}), flush=True)
    k = 1
    for _ in sys.stdin:
        start = time.perf_counter()
        for k in range(k, k + calls):
            g, jac = evaluate(k)
        print(json.dumps({"ms": (time.perf_counter() - start) / calls * 1e3}), flush=True)
        k += 1
    np.savez(out, g=g, jac=jac)


def start(tree: Path, robot: str, calls: int, out: Path) -> tuple[subprocess.Popen, dict]:
    """A child in ``tree`` with its problem built, and its size line."""
    proc = subprocess.Popen([sys.executable, __file__, "--child", robot, "--calls", str(calls), "--out", str(out)],
                            cwd=tree, env={"PYTHONPATH": str(tree), "PATH": "/usr/bin:/bin"}, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE)
    return proc, json.loads(proc.stdout.readline())


def timed(proc: subprocess.Popen) -> float:
    """One round of the child: milliseconds per evaluation."""
    proc.stdin.write("run\n")
    proc.stdin.flush()
    return json.loads(proc.stdout.readline())["ms"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old-ref")
    parser.add_argument("--robots", default="amber2,bolt")
    parser.add_argument("--rounds", type=int, default=9)
    parser.add_argument("--calls", type=int, default=10)
    parser.add_argument("--child")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    if args.child:
        child(args.child, args.calls, args.out)
        return
    if not args.old_ref:
        parser.error("--old-ref is required")
    import numpy as np

    work = Path(tempfile.mkdtemp())
    old = work / "old"
    old.mkdir()
    archive = subprocess.run(["git", "-C", str(REPO), "archive", args.old_ref], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(old)], input=archive, check=True)
    print(f"{'robot':<8} {'n':>6} {'m':>6} {'nnz':>7} {'old ms':>8} {'new ms':>8} {'old/new':>8} {'max |dg|':>9} "
          f"{'max |dJ|':>9}")
    for robot in args.robots.split(","):
        children = {name: start(tree, robot, args.calls, work / f"{name}.npz") for name, tree in (("old", old),
                                                                                                  ("new", REPO))}
        times: dict[str, list[float]] = {"old": [], "new": []}
        for _ in range(args.rounds):
            for name, (proc, _) in children.items():
                times[name].append(timed(proc))
        for proc, _ in children.values():
            proc.stdin.close()
            proc.wait()
        line = children["new"][1]
        a, b = np.load(work / "old.npz"), np.load(work / "new.npz")
        dg = float(np.max(np.abs(a["g"] - b["g"])))
        dj = float(np.max(np.abs(a["jac"] - b["jac"]))) if a["jac"].shape == b["jac"].shape else float("nan")
        t_old, t_new = min(times["old"]), min(times["new"])
        print(f"{robot:<8} {line['n']:>6} {line['m']:>6} {line['nnz']:>7} {t_old:>8.1f} {t_new:>8.1f} "
              f"{t_old / t_new:>8.2f} {dg:>9.1e} {dj:>9.1e}")


if __name__ == "__main__":
    main()
