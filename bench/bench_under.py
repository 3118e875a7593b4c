"""The under-actuated kneed biped's Theorem-1 problem: difference Jacobians (before) against exact ones, side by side.

``hzd optimize --subject data/subject1.csv --actuation under [--starts N]`` solves ``PHZDProblem`` by SLSQP
with the closed-form restricted Poincare map's periodicity rows. This times in one process, for each
number of starts asked for (default 1 and 3, seed 0, as the command runs it):

* the old way: ``PHZDProblem`` as it was at ``--old-ref`` (SLSQP's forward-difference Jacobians of every
  constraint row, 17 evaluations of the point, the clearance and the restricted map per Jacobian),
  loaded with ``git show`` into a temporary module (bench_phzd.old_problem_class);
* the new way: the current ``PHZDProblem`` (exact Jacobians: phzd_sensitivity and
  restricted_map_sensitivity),

each with its own PHZDConstraints and HybridZeroDynamics (no shared caches), and prints the wall time,
the SLSQP iterations (of every pass of every start; the result's count is the best start's last pass),
the constraint and Jacobian evaluations and the cost (11).
Usage: ``.venv/bin/python bench/bench_under.py [--starts 1,3] [--seed 0] [--which old,new] [--old-ref REF]``.
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "bench"))

import scipy.optimize  # noqa: E402

from hzd_cli.io.robot_library import RobotChoice  # noqa: E402
from hzd_cli.io.subject_csv import read_subject_csv  # noqa: E402
from hzd_cli.model.dynamics.hybrid_system import HybridSystem  # noqa: E402
from hzd_cli.model.optimization import phzd_problem  # noqa: E402
from hzd_cli.model.outputs.definitions import COMBINATIONS  # noqa: E402
from hzd_cli.model.outputs.human_outputs import HumanOutputs  # noqa: E402
from hzd_cli.model.zero_dynamics.closed_form_periodicity import ClosedFormPeriodicity  # noqa: E402
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import HybridZeroDynamics  # noqa: E402
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints  # noqa: E402
from hzd_cli.stages.fit import fit_subject  # noqa: E402
from hzd_cli.stages.optimize_theorem1 import FEASIBILITY_TOL, start_gait  # noqa: E402
from bench_phzd import old_problem_class  # noqa: E402

#: The last commit whose PHZDProblem gave SLSQP no constraint Jacobians (main before branch rmap-derivative).
OLD_REF = "049c7f3"
SUBJECT = REPO / "data" / "subject1.csv"


def counted(module, counts: dict[str, int]) -> None:
    """Make ``module.minimize`` (SLSQP) add its iterations and evaluations to ``counts``."""
    def minimize(*args, **kwargs):
        sol = scipy.optimize.minimize(*args, **kwargs)
        counts["iterations"] += int(sol.nit)
        counts["evaluations"] += int(sol.nfev)
        counts["jacobians"] += int(sol.njev)
        return sol
    module.minimize = minimize


def run(module, starts: int, seed: int) -> tuple[float, dict[str, int], object]:
    """One ``hzd optimize --actuation under`` solve with ``module``'s PHZDProblem: wall seconds, counts, result."""
    names = COMBINATIONS["Y1"]
    subject = read_subject_csv(SUBJECT)
    system = HybridSystem(RobotChoice.resolve("kneed_biped", SUBJECT).build(), "under")
    constraints = PHZDConstraints(system)
    template = start_gait(names, fit_subject(subject, names, "cwf"))
    counts = {"iterations": 0, "evaluations": 0, "jacobians": 0}
    counted(module, counts)
    problem = module.PHZDProblem(constraints, HumanOutputs.of_subject(subject, names), template,
                                 periodicity=ClosedFormPeriodicity(HybridZeroDynamics(system, constraints)))
    start = time.perf_counter()
    result = problem.solve(template, starts=starts, seed=seed, tolerance=FEASIBILITY_TOL)
    return time.perf_counter() - start, counts, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--starts", default="1,3", help="comma-separated numbers of starts")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--which", default="old,new", help="old, new or both")
    parser.add_argument("--old-ref", default=OLD_REF)
    args = parser.parse_args()
    logging.disable(logging.WARNING)
    modules = {"old": sys.modules[old_problem_class(args.old_ref).__module__], "new": phzd_problem}
    print(f"subject1, Y1, under-actuated; old = PHZDProblem at {args.old_ref}, new = the working tree")
    print(f"{'way':<5}{'starts':>7}{'wall s':>9}{'iterations':>12}{'evaluations':>13}{'jacobians':>11}"
          f"{'cost':>11}{'result its':>12}  ok  per start (cost, violation)")
    for starts in (int(s) for s in args.starts.split(",")):
        for way in args.which.split(","):
            seconds, counts, result = run(modules[way], starts, args.seed)
            history = ", ".join(f"({c:.5f}, {v:.1e})" for c, v, _ in result.history)
            print(f"{way:<5}{starts:>7}{seconds:9.2f}{counts['iterations']:12d}{counts['evaluations']:13d}"
                  f"{counts['jacobians']:11d}{result.cost:11.6f}{result.iterations:12d}  {'y' if result.success else 'n'}"
                  f"   {history}", flush=True)


if __name__ == "__main__":
    main()
