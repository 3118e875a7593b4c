"""The fully actuated Theorem-1 search as it was at a commit against the working tree's, side by side.

For every shipped subject, as ``hzd optimize --subject S`` runs it (kneed biped, Y1, partial HZD, 3
starts, seed 0), this times in one process ``PHZDSearch.solve`` of ``hzd_cli/model/optimization/
phzd_search.py`` at ``--old-ref`` (loaded with ``git show`` into a temporary module; the rest of the
package is the working tree's) and the working tree's, each with its own PHZDConstraints, and prints
per subject the wall seconds per start, both costs (11), their difference and the time ratio.
A warm-up solve of each (subject 1, one start) runs first and is reported apart. The issue's target
is 0.5 s per start on every subject.
Times are the least of ``--repeat`` runs of each way, in turn (default 3).
Usage: ``.venv/bin/python bench/bench_phzd_search.py --old-ref REF [--subjects subject1,subject11] [--repeat R]``.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "bench"))

from bench_phzd import compare, module_at, run_new, subject_paths  # noqa: E402

SEARCH_PATH = "hzd_cli/model/optimization/phzd_search.py"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old-ref", required=True)
    parser.add_argument("--starts", type=int, default=3)
    parser.add_argument("--subjects", default=None, help="comma-separated stems (default: every data/subject*.csv)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each way per subject (the least is shown)")
    args = parser.parse_args()
    logging.disable(logging.WARNING)
    old_cls = module_at(args.old_ref, SEARCH_PATH, "old_phzd_search").PHZDSearch
    compare(subject_paths(args.subjects), args.starts, 0, lambda *a: run_new(*a, cls=old_cls), run_new, args.repeat)


if __name__ == "__main__":
    main()
