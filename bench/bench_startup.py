"""Start-up of the ``hzd`` command line: whole-process wall time of ``--version`` and every ``--help``.

For ``hzd --version``, ``hzd --help`` and ``hzd COMMAND --help`` of every command (and subcommand)
this runs the installed console script ``repeats`` times in a fresh process and prints the median
wall time [s], beside the same invocation when every stage module is imported first, which is what
the command line did before its stages were imported lazily (the targets of issue 20: <= 0.3 s for
--version, <= 0.5 s for a command's --help). Results: docs/performance.md.
Usage: ``.venv/bin/python bench/bench_startup.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import pkgutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import hzd_cli.pipelines
import hzd_cli.stages
from hzd_cli.cli.main import hzd

#: The console script of the environment running this benchmark.
SCRIPT = Path(sys.executable).with_name("hzd")
#: Modules the eager command line imported at start-up: every stage and pipeline module.
EAGER_MODULES = sorted(m.name for package in (hzd_cli.stages, hzd_cli.pipelines)
                       for m in pkgutil.walk_packages(package.__path__, package.__name__ + "."))
#: ``hzd ARGS`` after importing :data:`EAGER_MODULES` (argv is passed after ``-c CODE``).
EAGER = ("import importlib, sys\n"
         f"for name in {EAGER_MODULES!r}:\n"
         "    importlib.import_module(name)\n"
         "from hzd_cli.cli.main import main\n"
         "sys.argv = ['hzd', *sys.argv[1:]]\n"
         "main()\n")


def invocations() -> list[list[str]]:
    """``--version``, ``--help`` and ``COMMAND [SUBCOMMAND] --help`` of every command."""
    found = [["--version"], ["--help"]]
    for name, command in sorted(hzd.commands.items()):
        subcommands = sorted(getattr(command, "commands", {}))
        found += [[name, sub, "--help"] for sub in subcommands] or [[name, "--help"]]
    return found


def median_wall_time(argv: list[str], repeats: int) -> float:
    """Median over ``repeats`` fresh processes of the wall time of ``argv`` [s] (output discarded)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="Processes per invocation (median of them).")
    args = parser.parse_args()
    print(f"{'invocation':36s} {'lazy [s]':>9s} {'eager [s]':>10s}")
    for argv in invocations():
        lazy = median_wall_time([str(SCRIPT), *argv], args.repeats)
        eager = median_wall_time([sys.executable, "-c", EAGER, *argv], args.repeats)
        print(f"{'hzd ' + ' '.join(argv):36s} {lazy:9.3f} {eager:10.3f}")


if __name__ == "__main__":
    main()
