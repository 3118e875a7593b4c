"""Start-up of the ``hzd`` command line: whole-process wall time of ``--version`` and every ``--help``.

For ``hzd --version``, ``hzd --help`` and ``hzd COMMAND --help`` of every command (and subcommand)
this runs the installed console script ``repeats`` times in a fresh process and prints the median
wall and CPU times [s] (the targets of issue 20: <= 0.3 s for --version, <= 0.5 s for a command's --help).
Beside ``--version`` and ``--help`` it prints the same invocation with every stage and pipeline
module imported first, which is what the command line did before its stages were imported lazily
(that import is the same for every command, so it is timed for those two only).
Results: docs/performance.md.
Usage: ``.venv/bin/python bench/bench_startup.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import pkgutil
import resource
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


def median_times(argv: list[str], repeats: int) -> tuple[float, float]:
    """Medians over ``repeats`` fresh processes of the wall time and of the CPU time (user + system)
    of ``argv`` [s] (output discarded). On a machine shared with other work the CPU time is what
    the wall time would be on an idle one."""
    walls, cpus = [], []
    for _ in range(repeats):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="Processes per invocation (median of them).")
    args = parser.parse_args()
    print(f"{'invocation':34s} {'wall [s]':>9s} {'cpu [s]':>8s} {'eager wall':>11s} {'eager cpu':>10s}")
    for argv in invocations():
        wall, cpu = median_times([str(SCRIPT), *argv], args.repeats)
        eager = "" if argv not in (["--version"], ["--help"]) else \
            "{:11.3f} {:10.3f}".format(*median_times([sys.executable, "-c", EAGER, *argv], args.repeats))
        print(f"{'hzd ' + ' '.join(argv):34s} {wall:9.3f} {cpu:8.3f} {eager}")


if __name__ == "__main__":
    main()
