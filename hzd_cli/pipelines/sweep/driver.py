"""The driver of a sweep: every item submitted to Dask, each result written to the library as it arrives.

Items are submitted at once; ``retries`` (:data:`RETRIES`) re-runs an item whose task
raised, and Dask reschedules an item whose worker died up to
``distributed.scheduler.allowed-failures`` times. An item that still fails is recorded
with status ``error``, which a resumed sweep runs again. Results are written batch by
batch as they complete (:class:`~hzd_cli.pipelines.library.library_file.LibraryWriter`,
copy-on-write), with one progress line per result (:class:`SweepProgress`), so that an
interrupted sweep (Ctrl-C, SIGTERM: :func:`terminate_as_interrupt`) keeps all it did.
SIGTERM only sets a flag that the driver polls: an exception raised by a signal handler can land
in a weakref callback or a ``__del__``, where Python drops it and the sweep would run on.
"""

from __future__ import annotations

import contextlib
import math
import signal
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from hzd_cli.errors import HzdError
from hzd_cli.io.artifact import utc_timestamp
from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.library_file import LibraryWriter
from hzd_cli.pipelines.sweep.plan import SweepItem

#: Re-runs of an item whose task raised an exception (not an hzd error) before it is recorded as an error.
RETRIES = 2
#: Period at which the driver looks for finished items and for a SIGTERM [s].
POLL_S = 0.1


class SweepInterrupted(HzdError):
    """The sweep was stopped (Ctrl-C or SIGTERM); the library holds every result that came in."""

    exit_code = 130


@dataclass
class SweepProgress:
    """Counts of a running sweep and the line printed per result."""

    total: int
    skipped: int
    labels: dict[str, str] = field(default_factory=dict)
    start: float = field(default_factory=time.perf_counter)
    ran: int = 0
    counts: dict[str, int] = field(default_factory=dict)

    def add(self, entry: Entry) -> str:
        self.ran += 1
        self.counts[entry.status] = self.counts.get(entry.status, 0) + 1
        done = self.skipped + self.ran
        remaining = self.total - done
        elapsed = time.perf_counter() - self.start
        left = remaining * elapsed / self.ran
        failed = sum(n for s, n in self.counts.items() if s not in ("ok", "unstable"))
        what = f"{entry.status}" + (f" cost {entry.cost:.3f}, max|lambda| {entry.max_magnitude:.2e}"
                                    if entry.stable else (f": {_shortened(entry.reason)}" if entry.reason
                                                          else ""))
        took = f" ({entry.seconds:.1f} s)" if math.isfinite(entry.seconds) else ""
        return (f"[{done}/{self.total}] {self.labels.get(entry.key, entry.key[:12])}: {what}{took}"
                f" | done {done}, failed {failed}, remaining {remaining}, ~{_duration(left)} left")


def _shortened(reason: str, width: int = 120) -> str:
    """The first line of a reason, cut to ``width`` characters."""
    line = reason.splitlines()[0]
    return line if len(line) <= width else line[:width - 3] + "..."


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    return f"{seconds:.0f} s" if seconds < 90 else f"{seconds / 60:.1f} min"


def drive(client: Any, todo: list[SweepItem], writer: LibraryWriter, tally: SweepProgress,
          say: Callable[[str], None], item: Callable[[dict[str, Any]], dict[str, Any]],
          stop: threading.Event | None = None) -> None:
    """Submit every item; write the results batch by batch as they complete.

    Raises:
        KeyboardInterrupt: ``stop`` was set (SIGTERM); the results written so far stay.
    """
    from dask.distributed import as_completed

    stop = stop or threading.Event()
    futures = {client.submit(item, i.task(), retries=RETRIES, pure=False): i for i in todo}
    pending = as_completed(futures)
    while not pending.is_empty():
        if stop.is_set():
            raise KeyboardInterrupt
        batch = pending.next_batch(block=False)
        if not batch:
            time.sleep(POLL_S)
            continue
        results = [_outcome(f, futures.pop(f)) for f in batch]
        for entry in writer.add(results):
            say(tally.add(entry))
    if stop.is_set():
        raise KeyboardInterrupt


def _outcome(future: Any, item: SweepItem) -> dict[str, Any]:
    try:
        return future.result()
    except Exception as error:  # noqa: BLE001 - the task's own exception after the retries, or KilledWorker
        return _lost(item, error)
    finally:
        future.release()


def _lost(item: SweepItem, error: BaseException) -> dict[str, Any]:
    """The result of an item whose task raised after its retries, or whose workers kept dying."""
    return {"key": item.key, "options": item.options, "stability": item.stability, "status": "error",
            "reason": f"{type(error).__name__}: {error} (after {1 + RETRIES} attempts at most)",
            "finished": utc_timestamp()}


@contextlib.contextmanager
def terminate_as_interrupt() -> Iterator[threading.Event]:
    """Yield the event that SIGTERM sets; :func:`drive` polls it and stops as Ctrl-C does.

    Off the main thread no handler can be installed, and the event is never set.
    """
    stop = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def request_stop(signum: int, frame: Any) -> None:
        stop.set()

    previous = signal.signal(signal.SIGTERM, request_stop)
    try:
        yield stop
    finally:
        signal.signal(signal.SIGTERM, previous)
