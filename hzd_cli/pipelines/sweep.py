"""``hzd sweep CONFIG.yaml``: a library of gaits, one optimize + stability per item, on Dask.

The YAML (flat, or under a ``sweep:`` section) names a base experiment and the axes::

    base:                  # optimize-phzd options every item shares, or a YAML file whose
      starts: 1            # optimize-phzd (and stability) sections give them
    axes:                  # option -> values; the items are their product
      subject: [data/subject1.csv, data/subject2.csv]
      outputs: [Y1, Y6]
      speed: [0.9, 1.2]
    items:                 # and/or an explicit list of option sets (over the base)
      - {subject: data/subject3.csv, outputs: Y3, step_length: 0.55}
    stability: {verify: false}   # options of the stability check (default: no perturbed run)
    output: out/sweep/lib.h5     # the library [default: out/sweep/<config stem>.h5]
    workers: 2                   # processes of the local cluster [default: one per core]
    scheduler: tcp://host:8786   # an existing Dask scheduler instead of a local cluster

An axis may be any optimize-phzd option but ``output`` (subject files, robot, params,
outputs, actuation, hzd, speed or step_length as constraints, max_step_time, epsilon,
starts, seed). Each item runs :func:`run_item` on a Dask worker: the optimize stage and the
stability stage on its artifact in a temporary folder, returning a small plain dict. The
driver submits every item (``retries`` re-runs an item whose task raised; an item whose
worker died is rescheduled by Dask up to ``distributed.scheduler.allowed-failures`` times),
writes each result to the library as it arrives (:mod:`hzd_cli.pipelines.library.library_file`) and
prints one progress line per result on stderr.

Resume: an item's key is the sha256 of its resolved optimize-phzd and stability options,
the sha256 of every file it reads (subject, fit, robot files) and the package version (not
hzd's sources: after changing the code, write a new library). Items whose key is in the
library with a final status (ok, unstable, infeasible, failed) are not run again; items
recorded as ``error`` (an exception or a lost worker) are.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime as _dt
import hashlib
import itertools
import json
import logging
import math
import os
import signal
import socket
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hzd_cli import __version__
from hzd_cli.errors import ConfigError, HzdError, InfeasibleError
from hzd_cli.io.artifact import read_artifact, sha256_of
from hzd_cli.io.config import load_yaml, resolve, section_of, setting
from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.families import options_label, varying_options
from hzd_cli.pipelines.library.library_file import Library, LibraryWriter
from hzd_cli.pipelines.run import _input_fields, _read_files
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.stability import StabilityConfig, run_stability

#: Re-runs of an item whose task raised an exception (not an hzd error) before it is recorded as an error.
RETRIES = 2
#: Keys of the sweep's YAML mapping (the scalars are :class:`SweepConfig`'s, flags win over them).
SWEEP_KEYS = ("base", "axes", "items", "stability", "output", "workers", "scheduler")
#: Options of optimize-phzd that are files (sent to workers as absolute paths).
PATH_OPTIONS = ("subject", "fit")
#: Seconds to wait for a scheduler given by address, and for its first worker.
CONNECT_TIMEOUT, WORKER_TIMEOUT = 20, 60


@dataclass
class SweepConfig:
    """Options of ``hzd sweep`` (the YAML's scalar keys; flags win over them)."""

    config: Path = setting(help="YAML file with the base experiment and the axes of the sweep.", positional=True,
                           metavar="CONFIG.yaml")
    scheduler: str | None = setting(None, "Address of a running Dask scheduler (tcp://HOST:PORT) to submit the "
                                    "items to [default: start a local cluster and stop it at the end].",
                                    metavar="ADDRESS")
    workers: int | None = setting(None, "Worker processes of the local cluster (one thread each) [default: one "
                                  "per core].", metavar="N")
    output: Path | None = setting(None, "The library [default: the YAML's output, else out/sweep/<config "
                                  "stem>.h5]; an existing one is resumed.", short="-o", metavar="LIBRARY.h5")


@dataclass(frozen=True)
class SweepItem:
    """One optimize + stability run of a sweep.

    Attributes:
        key: sha256 of its resolved options, input file hashes and the package version.
        options: Its resolved optimize-phzd options (paths as given, without ``output``).
        stability: Its stability options (without ``gait`` and ``output``).
        label: Short label from the options that vary over the sweep.
    """

    key: str
    options: dict[str, Any]
    stability: dict[str, Any]
    label: str

    def task(self) -> dict[str, Any]:
        """What a worker gets: plain values, files as absolute paths (a worker may run elsewhere)."""
        run = {k: str(Path(v).resolve()) if k in PATH_OPTIONS and v is not None else v for k, v in self.options.items()}
        if Path(str(run["robot"])).suffix:
            run["robot"] = str(Path(run["robot"]).resolve())
        return {"key": self.key, "options": self.options, "run_options": run, "stability": self.stability}


@dataclass
class SweepPlan:
    """Every item of a sweep, resolved and keyed before anything runs."""

    items: list[SweepItem]
    resolved: dict[str, Any]
    inputs: dict[str, Path]
    output: Path


def plan_sweep(config: SweepConfig) -> tuple[SweepConfig, SweepPlan]:
    """Read and check the YAML, expand the axes into items and key them.

    Raises:
        ConfigError: the YAML or a flag is wrong (naming the file and key); nothing runs then.
    """
    file = Path(config.config)
    values, prefix = section_of(load_yaml(file), "sweep", file)
    unknown = [k for k in values if k not in SWEEP_KEYS]
    if unknown:
        raise ConfigError(f"unknown key; a sweep's keys are: {', '.join(SWEEP_KEYS)}", file=file,
                          key=f"{prefix}{unknown[0]}")
    given = {f.name: getattr(config, f.name) for f in dataclasses.fields(config) if getattr(config, f.name) is not None}
    config = resolve(SweepConfig, file_values={k: values[k] for k in ("output", "workers", "scheduler") if k in values},
                     file=file, prefix=prefix, flags=given)
    if config.scheduler and config.workers:
        raise ConfigError("--workers sizes the local cluster; a scheduler given by address has its own workers",
                          key="--workers", hint="leave out --workers (or --scheduler)")
    base, base_stability = _base(values.get("base"), file, prefix)
    stability = _checked(StabilityConfig, {"verify": False, **base_stability, **_mapping(values, "stability", file,
                                                                                          prefix)},
                         file, f"{prefix}stability.", reserved=("gait", "output"))
    stability = _resolved(StabilityConfig, stability, {"gait": Path(".")}, ("gait", "output"))
    option_sets = _expand(values, base, file, prefix)
    hashes: dict[Path, str] = {}
    items, inputs = [], {}
    names = varying_options(option_sets, exclude=())
    for options in option_sets:
        if "subject" not in options:
            raise ConfigError("an item has no subject: give one in 'base' or as an axis", file=file,
                              key=f"{prefix}axes.subject")
        options = _resolved(OptimizeConfig, options, {}, ("output",))
        files = _read_files(OptimizeConfig(**options), _input_fields(OptimizeConfig, ("output",)))
        inputs |= {str(p): p for p in files}
        for p in files:
            if p not in hashes:
                hashes[p] = _hash(p, file)
        key = item_key(options, stability, {str(p): hashes[p] for p in files})
        items.append(SweepItem(key, _plain(options), stability, options_label(options, names)))
    items = list({item.key: item for item in items}.values())
    output = config.output or Path("out") / "sweep" / f"{file.stem}.h5"
    resolved = {"base": _plain(base), "axes": values.get("axes") or {}, "items": values.get("items") or [],
                "stability": stability, "output": str(output), "workers": config.workers,
                "scheduler": config.scheduler, "count": len(items)}
    return dataclasses.replace(config, output=output), SweepPlan(items, resolved, inputs, output)


def item_key(options: dict[str, Any], stability: dict[str, Any], hashes: dict[str, str]) -> str:
    """sha256 of an item's resolved options, its input files' sha256 and the package version."""
    payload = {"optimize": _plain(options), "stability": stability, "inputs": hashes, "version": __version__}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def _base(base: Any, file: Path, prefix: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The base experiment's optimize-phzd options and stability options."""
    if base is None:
        return {}, {}
    if isinstance(base, str):
        path = Path(base)
        data = load_yaml(path)
        optimize, sub = section_of(data, "optimize-phzd", path)
        stability = section_of(data, "stability", path)[0] if sub else {}
        return _checked(OptimizeConfig, optimize, path, sub, reserved=("output",)), stability
    if not isinstance(base, dict):
        raise ConfigError("'base' is a mapping of optimize-phzd options or a YAML file", file=file,
                          key=f"{prefix}base")
    return _checked(OptimizeConfig, base, file, f"{prefix}base.", reserved=("output",)), {}


def _expand(values: dict[str, Any], base: dict[str, Any], file: Path, prefix: str) -> list[dict[str, Any]]:
    """Option sets of the items: the base with the product of the axes, then the explicit items."""
    axes = _mapping(values, "axes", file, prefix)
    listed = values.get("items") or []
    if not isinstance(listed, list) or not all(isinstance(i, dict) for i in listed):
        raise ConfigError("'items' is a list of mappings of optimize-phzd options", file=file, key=f"{prefix}items")
    if not axes and not listed:
        raise ConfigError("nothing to sweep: give 'axes' (their product is swept) or 'items'", file=file,
                          key=f"{prefix}axes")
    columns = {}
    for name, raw in axes.items():
        raw = raw if isinstance(raw, list) else [raw]
        if not raw:
            raise ConfigError("an axis needs at least one value", file=file, key=f"{prefix}axes.{name}")
        checked = [_checked(OptimizeConfig, {name: v}, file, f"{prefix}axes.", reserved=("output",)) for v in raw]
        columns[next(iter(checked[0]))] = [next(iter(c.values())) for c in checked]
    sets = [base | dict(zip(columns, combo)) for combo in itertools.product(*columns.values())] if axes else []
    sets += [base | _checked(OptimizeConfig, item, file, f"{prefix}items[{k}].", reserved=("output",))
             for k, item in enumerate(listed)]
    return sets


def _mapping(values: dict[str, Any], name: str, file: Path, prefix: str) -> dict[str, Any]:
    value = values.get(name) or {}
    if not isinstance(value, dict):
        raise ConfigError("must be a mapping", file=file, key=f"{prefix}{name}")
    return value


def _checked(cls: type, values: dict[str, Any], file: Path, where: str, reserved: tuple[str, ...]) -> dict[str, Any]:
    """The given options of a stage's dataclass, typed and checked (errors name the file and key)."""
    names = [str(k).replace("-", "_") for k in values]
    for raw_key, name in zip(values, names):
        if name in reserved:
            raise ConfigError("the sweep sets this itself (every item writes into a temporary folder of its worker; "
                              "the library is the sweep's output)", file=file, key=f"{where}{raw_key}")
    # required options not given here (a subject from another axis, the gait) get a stand-in file
    stand_ins = {f.name: Path(".") for f in dataclasses.fields(cls) if f.name not in names
                 and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING}
    config = resolve(cls, file_values=values, file=file, prefix=where, flags=stand_ins)
    return {name: getattr(config, name) for name in names}


def _resolved(cls: type, options: dict[str, Any], placeholders: dict[str, Any], drop: tuple[str, ...]) -> dict[str, Any]:
    """Every option of a stage (defaults filled in) but those the sweep sets itself."""
    config = cls(**placeholders, **options)
    return {f.name: getattr(config, f.name) for f in dataclasses.fields(cls) if f.name not in drop}


def _hash(path: Path, file: Path) -> str:
    """sha256 of an item's input file; a missing one stops the sweep before anything runs."""
    if not path.is_file():
        raise ConfigError(f"an item's input file does not exist: {path}", file=file,
                          hint="paths are relative to the folder hzd runs in (the repository root)")
    return sha256_of(path)


def _plain(options: dict[str, Any]) -> dict[str, Any]:
    return {k: str(v) if isinstance(v, Path) else v for k, v in options.items()}


# -- the item, on a worker ----------------------------------------------------------------------
def run_item(task: dict[str, Any]) -> dict[str, Any]:
    """Optimize and check one item in a temporary folder; the small plain result the library stores.

    An hzd error is an outcome (``infeasible``, ``failed``); any other exception propagates, so
    that Dask retries the item.
    """
    start = time.perf_counter()
    result = {"key": task["key"], "options": task["options"], "stability": task["stability"],
              "worker": f"{socket.gethostname()}:{os.getpid()}", "status": "ok", "reason": ""}
    with tempfile.TemporaryDirectory(prefix="hzd-sweep-item-") as tmp:
        result |= _optimize_and_check(task, Path(tmp))
    result["seconds"] = time.perf_counter() - start
    result["finished"] = _now()
    return result


def _optimize_and_check(task: dict[str, Any], folder: Path) -> dict[str, Any]:
    options = {k: Path(v) if k in PATH_OPTIONS and v is not None else v for k, v in task["run_options"].items()}
    try:
        optimized = run_optimize(OptimizeConfig(**options, output=folder / "optimize.h5"))
    except InfeasibleError as error:
        return {"status": "infeasible", "reason": str(error)}
    except HzdError as error:
        return {"status": "failed", "reason": f"optimize: {error}"}
    with read_artifact(optimized.artifact, "optimize") as h5:
        gait_yaml = str(h5.attrs["gait_yaml"])
    out = {"cost": float(optimized.result.cost), "v_hip": float(optimized.spec.gait.v_hip),
           "step_length": optimized.step_length, "gait_yaml": gait_yaml, "optimize_seconds": optimized.result.seconds}
    try:
        checked = run_stability(StabilityConfig(gait=optimized.artifact, output=folder / "stability.h5",
                                                **task["stability"]))
    except HzdError as error:
        return out | {"status": "failed", "reason": f"stability: {error}"}
    r = checked.result
    top = float(np.max(r.magnitudes))
    return out | {"status": "ok" if r.stable else "unstable", "reason": "" if r.stable else
                  f"max |lambda| = {top:.4f} >= 1", "max_magnitude": top, "fixed_point": r.fixed_point.tolist(),
                  "eigenvalues_real": r.eigenvalues.real.tolist(), "eigenvalues_imag": r.eigenvalues.imag.tolist(),
                  "stability_seconds": checked.seconds}


def _lost(item: SweepItem, error: BaseException) -> dict[str, Any]:
    """The result of an item whose task raised after its retries, or whose workers kept dying."""
    return {"key": item.key, "options": item.options, "stability": item.stability, "status": "error",
            "reason": f"{type(error).__name__}: {error} (after {1 + RETRIES} attempts at most)", "finished": _now()}


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


# -- the driver ---------------------------------------------------------------------------------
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
    say = progress or _print_stderr
    start = time.perf_counter()
    config, plan = plan_sweep(config)
    writer = LibraryWriter.open(plan.output, plan.resolved, plan.inputs)
    done = writer.done()
    todo = [i for i in plan.items if i.key not in done]
    tally = SweepProgress(len(plan.items), len(plan.items) - len(todo), {i.key: i.label for i in plan.items})
    say(f"{len(plan.items)} items: {tally.skipped} done already in {plan.output}, {len(todo)} to run")
    where = "nothing to run"
    with _terminate_as_interrupt():
        try:
            if todo:
                with dask_client(config.scheduler, config.workers) as (client, where):
                    say(f"running on {where}")
                    _drive(client, todo, writer, tally, say, item)
        except KeyboardInterrupt:
            finished = len(writer.done())
            raise SweepInterrupted(f"sweep interrupted; {plan.output} holds the {finished} items done so far",
                                   hint="run the same command again: it resumes, running only the missing items") \
                from None
    return SweepResult(config, plan, Library(plan.output, writer.entries), tally.ran, tally.skipped,
                       time.perf_counter() - start, where)


def _drive(client: Any, todo: list[SweepItem], writer: LibraryWriter, tally: SweepProgress,
           say: Callable[[str], None], item: Callable[[dict[str, Any]], dict[str, Any]]) -> None:
    """Submit every item; write the results batch by batch as they complete."""
    from dask.distributed import as_completed

    futures = {client.submit(item, i.task(), retries=RETRIES, pure=False): i for i in todo}
    for batch in as_completed(futures).batches():
        results = [_outcome(f, futures.pop(f)) for f in batch]
        for entry in writer.add(results):
            say(tally.add(entry))


def _outcome(future: Any, item: SweepItem) -> dict[str, Any]:
    try:
        return future.result()
    except Exception as error:  # noqa: BLE001 - the task's own exception after the retries, or KilledWorker
        return _lost(item, error)
    finally:
        future.release()


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None) -> Iterator[tuple[Any, str]]:
    """A Dask client: of the scheduler at ``scheduler``, else of a local cluster started and stopped here.

    Yields:
        The client and a description of the cluster for the report.
    """
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError) as error:
            raise ConfigError(f"cannot reach the Dask scheduler at {scheduler} ({error})", key="--scheduler",
                              hint="start one ('dask scheduler', then 'dask worker ADDRESS') or leave out "
                                   "--scheduler to run on a local cluster") from error
        with client:
            try:
                client.wait_for_workers(1, timeout=WORKER_TIMEOUT)
            except TimeoutError as error:
                raise ConfigError(f"the Dask scheduler at {scheduler} has had no worker for {WORKER_TIMEOUT} s",
                                  key="--scheduler", hint="start one: dask worker ADDRESS") from error
            yield client, f"the Dask scheduler at {scheduler} ({len(client.nthreads())} workers)"
        return
    n = workers or default_workers()
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address="127.0.0.1:0", silence_logs=logging.CRITICAL) as cluster, \
            Client(cluster) as client:
        yield client, f"a local Dask cluster of {n} worker process{'es' if n > 1 else ''}"


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


@contextlib.contextmanager
def _terminate_as_interrupt() -> Iterator[None]:
    """SIGTERM raises KeyboardInterrupt (as Ctrl-C does), so that the cluster is stopped cleanly."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _print_stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)
