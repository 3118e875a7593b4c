"""The fully actuated Theorem-1 problem: the SLSQP solver it replaced against multi-start IPOPT, side by side.

For every shipped subject (data/subject*.csv), as ``hzd optimize --subject S`` runs it (kneed biped,
Y1, partial HZD, the default 3 starts and seed 0), this times in one process

* the old way: ``PHZDProblem.solve`` (scipy SLSQP, forward-difference constraint Jacobians, clearance
  imposed at 4 then 18 fractions) as it was at ``--old-ref``, loaded with ``git show`` into a
  temporary module (the class stays out of the package);
* the new way: ``PHZDSearch.solve`` (IPOPT, exact derivatives, clearance rows where the best start scuffs),

each with its own PHZDConstraints (no shared caches), and prints per subject the wall time per
start, the cost (11), the new/old cost difference and the time ratio old/new. A warm-up solve of
each (subject 1, one start; it loads casadi's IPOPT plugin) runs first and is reported apart.
Usage: ``.venv/bin/python bench/bench_phzd.py [--starts N] [--seed S] [--subjects subject1,subject11]
[--old-ref REF]``.
"""

from __future__ import annotations

import argparse
import importlib.util
import logging
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from hzd_cli.io.robot_library import RobotChoice  # noqa: E402
from hzd_cli.io.subject_csv import read_subject_csv  # noqa: E402
from hzd_cli.model.dynamics.hybrid_system import HybridSystem  # noqa: E402
from hzd_cli.model.optimization.phzd_nlp import PHZDTargets  # noqa: E402
from hzd_cli.model.optimization.phzd_search import PHZDSearch  # noqa: E402
from hzd_cli.model.outputs.definitions import COMBINATIONS  # noqa: E402
from hzd_cli.model.outputs.human_outputs import HumanOutputs  # noqa: E402
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints  # noqa: E402
from hzd_cli.stages.fit import fit_subject  # noqa: E402
from hzd_cli.stages.optimize_theorem1 import FEASIBILITY_TOL, start_gait  # noqa: E402

#: The last commit whose fully actuated path used SLSQP.
OLD_REF = "284e7b157d20cfbdfc9aa2ac5746165d61b26280"
OLD_PATH = "hzd_cli/model/optimization/phzd_problem.py"


def module_at(ref: str, path: str, name: str):
    """The module at ``path`` as it was at ``ref``, imported from a temporary file as ``name``."""
    source = subprocess.run(["git", "-C", str(REPO), "show", f"{ref}:{path}"], check=True,
                            capture_output=True, text=True).stdout
    file = Path(tempfile.mkdtemp()) / f"{name}.py"
    file.write_text(source)
    spec = importlib.util.spec_from_file_location(name, file)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module                # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def old_problem_class(ref: str):
    """PHZDProblem as it was at ``ref``, imported from a temporary file."""
    return module_at(ref, OLD_PATH, "old_phzd_problem").PHZDProblem


def pieces(subject_path: Path):
    """The subject's robot system, human outputs and start gait (the fit), as run_optimize builds them."""
    names = COMBINATIONS["Y1"]
    subject = read_subject_csv(subject_path)
    system = HybridSystem(RobotChoice.resolve("kneed_biped", subject_path, None, "ames").build(), "full")
    data = HumanOutputs.of_subject(subject, names)
    return system, data, start_gait(names, fit_subject(subject, names, "cwf"))


def run_old(cls, system, data, template, starts: int, seed: int) -> tuple[float, float, bool]:
    problem = cls(PHZDConstraints(system), data, template)
    start = time.perf_counter()
    result = problem.solve(template, starts=starts, seed=seed, tolerance=FEASIBILITY_TOL)
    return time.perf_counter() - start, result.cost, result.success


def run_new(system, data, template, starts: int, seed: int, cls=PHZDSearch) -> tuple[float, float, bool]:
    search = cls(PHZDConstraints(system), data, template, PHZDTargets(False, data.duration))
    start = time.perf_counter()
    result = search.solve(template, starts=starts, seed=seed, tolerance=FEASIBILITY_TOL)
    return time.perf_counter() - start, result.cost, result.success


def subject_paths(stems: str | None) -> list[Path]:
    """data/<stem>.csv for comma-separated stems, or every data/subject*.csv in subject order."""
    if stems:
        return [REPO / "data" / f"{s}.csv" for s in stems.split(",")]
    return sorted((REPO / "data").glob("subject*.csv"), key=lambda p: (len(p.stem), p.stem))


def compare(paths: list[Path], starts: int, seed: int, old, new, repeat: int = 1) -> None:
    """Warm up both ways on subject 1, then print per subject: seconds per start (the least of
    ``repeat`` runs, old and new in turn: the machine's speed drifts), costs, ratio."""
    warm = pieces(REPO / "data" / "subject1.csv")
    print(f"warm-up (subject1, 1 start, excluded below): old {old(*warm, 1, 0)[0]:.2f} s, "
          f"new {new(*warm, 1, 0)[0]:.2f} s")
    print(f"{starts} starts, seed {seed}; times are wall seconds per start, the least of {repeat} runs")
    print(f"{'subject':<14}{'old s/start':>12}{'old cost':>11}{'new s/start':>12}{'new cost':>11}"
          f"{'new-old':>10}{'old/new':>9}  ok")
    worst = {"old": 0.0, "new": 0.0}
    for path in paths:
        system, data, template = pieces(path)
        runs = [(old(system, data, template, starts, seed), new(system, data, template, starts, seed))
                for _ in range(repeat)]
        (_, c_old, ok_old), (_, c_new, ok_new) = runs[0]
        t_old, t_new = min(r[0][0] for r in runs), min(r[1][0] for r in runs)
        worst = {"old": max(worst["old"], t_old / starts), "new": max(worst["new"], t_new / starts)}
        print(f"{path.stem:<14}{t_old / starts:12.3f}{c_old:11.6f}{t_new / starts:12.3f}{c_new:11.6f}"
              f"{c_new - c_old:+10.2e}{t_old / t_new:9.2f}  {'y' if ok_old else 'n'}{'y' if ok_new else 'n'}",
              flush=True)
    print(f"slowest: old {worst['old']:.3f} s per start, new {worst['new']:.3f} s per start")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--starts", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--subjects", default=None, help="comma-separated stems (default: every data/subject*.csv)")
    parser.add_argument("--old-ref", default=OLD_REF)
    parser.add_argument("--repeat", type=int, default=1, help="runs of each way per subject (the least is shown)")
    args = parser.parse_args()
    logging.disable(logging.WARNING)
    old_cls = old_problem_class(args.old_ref)
    compare(subject_paths(args.subjects), args.starts, args.seed, lambda *a: run_old(old_cls, *a), run_new, args.repeat)


if __name__ == "__main__":
    main()
