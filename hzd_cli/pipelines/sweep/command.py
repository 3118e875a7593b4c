"""``hzd sweep CONFIG.yaml``: a library of gaits, one optimize + stability per item, on Dask.

:func:`run_sweep` plans the sweep (:mod:`~hzd_cli.pipelines.sweep.plan`: every option
checked and every item keyed before anything runs), skips the items the library holds with
a final status, runs the others on a cluster (:mod:`~hzd_cli.pipelines.sweep.cluster`)
through the driver (:mod:`~hzd_cli.pipelines.sweep.driver`), each one
:func:`~hzd_cli.pipelines.sweep.worker.run_item` on a worker, and reports what the library
holds of its items (:class:`SweepResult`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from hzd_cli.errors import Interrupted
from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.library_file import Library, LibraryWriter
from hzd_cli.pipelines.progress import print_stderr
from hzd_cli.pipelines.sweep.cluster import dask_client
from hzd_cli.pipelines.sweep.driver import (
    SweepInterrupted,
    SweepProgress,
    drive,
    terminate_as_interrupt,
)
from hzd_cli.pipelines.sweep.plan import SweepConfig, SweepPlan, plan_sweep
from hzd_cli.pipelines.sweep.worker import run_item


@dataclass
class SweepResult:
    """What a sweep did: its items' outcomes (from the library), what ran, the time."""

    config: SweepConfig
    plan: SweepPlan
    library: Library
    ran: int
    skipped: int
    seconds: float
    where: str

    @property
    def entries(self) -> list[Entry]:
        """The library's entries of this sweep's items."""
        keys = {item.key for item in self.plan.items}
        return [e for e in self.library.entries if e.key in keys]

    def summary(self) -> dict[str, Any]:
        mine = Library(self.library.path, self.entries).summary()
        return {"stage": "sweep", **mine, "ran": self.ran, "skipped": self.skipped, "seconds": self.seconds,
                "cluster": self.where, "library_items": len(self.library.entries)}

    def report(self) -> str:
        s = self.summary()
        ran = f"{self.ran} ran on {self.where}" if self.ran else "nothing to run"
        return "\n".join([f"sweep of {len(self.plan.items)} items: {ran}, {self.skipped} were in the library "
                          f"already; {self.seconds:.1f} s; library {self.library.path}",
                          Library(self.library.path, self.entries).report()]
                         + ([f"(the library holds {s['library_items']} items in all)"]
                            if s["library_items"] != s["items"] else []))


def run_sweep(config: SweepConfig, progress: Callable[[str], None] | None = None,
              item: Callable[[dict[str, Any]], dict[str, Any]] = run_item) -> SweepResult:
    """Run the items of a sweep that the library lacks, on Dask; write each result as it arrives.

    Args:
        config: The sweep's options (its YAML and flags).
        progress: Called with one line per event (default: printed on stderr).
        item: The function a worker runs per item (a test may wrap :func:`run_item`).

    Raises:
        ConfigError: the YAML is wrong or the scheduler unreachable (nothing runs then).
        SweepInterrupted: stopped by Ctrl-C or SIGTERM; the results so far are in the library.
    """
    say = progress or print_stderr
    start = time.perf_counter()
    config, plan = plan_sweep(config)
    writer = LibraryWriter.open(plan.output, plan.resolved, plan.inputs)
    done = writer.done()
    todo = [i for i in plan.items if i.key not in done]
    tally = SweepProgress(len(plan.items), len(plan.items) - len(todo), {i.key: i.label for i in plan.items})
    say(f"{len(plan.items)} items: {tally.skipped} done already in {plan.output}, {len(todo)} to run")
    where = "nothing to run"
    with terminate_as_interrupt() as stop:
        try:
            if todo:
                with dask_client(config.scheduler, config.workers) as (client, where):
                    say(f"running on {where}")
                    drive(client, todo, writer, tally, say, item, stop)
        except (KeyboardInterrupt, Interrupted):
            finished = len(writer.done())
            raise SweepInterrupted(f"sweep interrupted; {plan.output} holds the {finished} items done so far",
                                   hint="run the same command again: it resumes, running only the missing items") \
                from None
    return SweepResult(config, plan, Library(plan.output, writer.entries), tally.ran, tally.skipped,
                       time.perf_counter() - start, where)

