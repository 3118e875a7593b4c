"""Gait libraries: the HDF5 file ``hzd sweep`` fills, and ``hzd library`` that queries it.

A library is an artifact of kind ``library`` (root attributes as every artifact, see
:mod:`hzd_cli.io.artifact`; ``config_yaml`` is the resolved sweep of the latest run,
``inputs_json`` every input file of every run, and ``updated`` the time of the last
result written). Its layout:

=====================================  ================================================
``index/<column>`` (N,)                one row per item, in the order the results came
                                       in; every column a dataset with attrs ``unit``
                                       and ``description`` (see :data:`COLUMNS`)
``index/key``                          the item's key: sha256 of its resolved
                                       optimize-phzd and stability options, the sha256
                                       of its input files and the package version
``index/subject`` ... ``index/fit``    the item's optimize-phzd options (the axes):
                                       subject, robot, params, placement, outputs,
                                       actuation, hzd, speed (required v_hip, NaN: free),
                                       step_length (required, NaN: free), max_step_time
                                       (NaN: the human step's), epsilon, starts, seed, fit
``index/status``, ``index/reason``     ``ok`` (feasible and stable), ``unstable``,
                                       ``infeasible``, ``failed`` (another hzd error),
                                       ``error`` (an exception, or a worker lost, after
                                       the retries); the error message, else empty
``index/cost`` ... ``index/worker``    cost (11), max eigenvalue magnitude, achieved
                                       v_hip and step length, seconds the item took on
                                       its worker, time finished (ISO 8601), the worker
``gaits/<key>``                        one group per item that produced a gait (ok,
                                       unstable, and failed in stability)
``gaits/<key>`` attrs ``gait_yaml``    the gait as the optimize artifact stores it (robot
                                       choice with generated parameters, actuation, eps,
                                       outputs and parameters, tau offset, initial state)
``gaits/<key>`` attrs ``options_yaml`` the item's resolved optimize-phzd options;
                                       ``stability_yaml`` its stability options;
                                       ``status``, ``cost``, ``max_magnitude``, ``v_hip``
                                       as in its index row
``gaits/<key>/fixed_point`` (2 nq,)    fixed point of the Poincare map (q, v) on the guard
``gaits/<key>/eigenvalues`` (k,)       eigenvalues of its Jacobian (complex), by
                                       decreasing magnitude; ``magnitudes`` beside
=====================================  ================================================

Writes are copy-on-write: each batch of results is added to a copy of the file that is
renamed over it, so an interrupted sweep (Ctrl-C, a kill, a crash) always leaves the
last complete library and a reader never sees a half-written one. The index columns are
resizable datasets, extended in place in that copy.

``hzd library LIBRARY.h5 [--speed V]`` prints the summary table (one row per family of
gaits, i.e. the items that differ only in speed, seed and starts; one column per speed),
draws cost and max |eigenvalue| against speed, and with ``--speed`` picks a gait: the
stable gait at that speed, else the parameters interpolated linearly between the two
stable neighbours of one family that bracket it (checked by ``hzd stability`` on the
result), else the nearest stable gait. The gait is written as a gait YAML that ``hzd
simulate``, ``hzd stability`` and ``hzd export-trajectory`` take.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import shutil
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ArtifactError, ConfigError, HzdError
from hzd_cli.io.artifact import (
    artifact_inputs,
    read_artifact,
    read_strings,
    sha256_of,
    write_artifact,
)
from hzd_cli.io.config import setting
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.stages.figures.style import new_figure, paper_style, save
from hzd_cli.stages.stability import (
    StabilityConfig,
    StabilityStageResult,
    run_stability,
)

#: Index columns: name -> (type, unit, description). The option columns are the optimize-phzd options.
COLUMNS: dict[str, tuple[type, str, str]] = {
    "key": (str, "", "sha256 of the item's resolved options, input file hashes and package version"),
    "subject": (str, "", "subject file"),
    "robot": (str, "", "robot"),
    "params": (str, "", "published parameter set ('' for the subject's)"),
    "placement": (str, "", "kneed-biped mass placement"),
    "outputs": (str, "", "output combination"),
    "actuation": (str, "", "domain cycle"),
    "hzd": (str, "", "partial or full HZD"),
    "speed": (float, "m/s", "required hip velocity (NaN: free)"),
    "step_length": (float, "m", "required step length (NaN: free)"),
    "max_step_time": (float, "s", "bound on tau(vartheta) (NaN: the human step's duration)"),
    "epsilon": (float, "1/s", "controller gain"),
    "starts": (int, "", "starts of the multi-start search"),
    "seed": (int, "", "seed of the perturbed starts"),
    "fit": (str, "", "fit artifact started from ('' for none)"),
    "status": (str, "", "ok, unstable, infeasible, failed or error"),
    "reason": (str, "", "why an item is not ok (the error message)"),
    "cost": (float, "", "human-data cost (11) of the gait (NaN: none)"),
    "max_magnitude": (float, "", "largest Poincare eigenvalue magnitude (NaN: not computed)"),
    "v_hip": (float, "m/s", "hip velocity of the gait"),
    "step_length_achieved": (float, "m", "swing foot ahead of the stance foot at impact"),
    "seconds": (float, "s", "time the item took on its worker"),
    "finished": (str, "", "time the item finished (ISO 8601, UTC)"),
    "worker": (str, "", "host:pid of the worker that ran it"),
}
#: The optimize-phzd options an index row records (and a sweep may vary).
OPTION_COLUMNS = ("subject", "robot", "params", "placement", "outputs", "actuation", "hzd", "speed", "step_length",
                  "max_step_time", "epsilon", "starts", "seed", "fit")
#: Statuses of items that are done: a resumed sweep does not run them again ("error" items it does).
FINAL_STATUSES = ("ok", "unstable", "infeasible", "failed")
#: Options that do not separate families of gaits (the speed is what a family varies).
NOT_FAMILY = ("speed", "seed", "starts")
#: Interpolations ``hzd library --speed`` checks (best brackets first) before it gives the nearest gait.
MAX_INTERPOLATIONS = 3


@dataclass(frozen=True)
class Entry:
    """One row of a library's index: an item's options and its outcome.

    Attributes:
        key: The item's key (see :data:`COLUMNS`).
        options: Its optimize-phzd options (None where unset).
        status: ``ok``, ``unstable``, ``infeasible``, ``failed`` or ``error``.
        reason: Why it is not ok (empty when ok).
        cost: Cost (11) of its gait (NaN without one).
        max_magnitude: Largest Poincare eigenvalue magnitude (NaN when not computed).
        v_hip: Hip velocity of the gait [m/s] (NaN without one).
        step_length: Step length of the gait at impact [m] (NaN without one).
        seconds: Time the item took on its worker [s].
        finished: When it finished (ISO 8601).
        worker: host:pid of its worker.
    """

    key: str
    options: dict[str, Any]
    status: str
    reason: str = ""
    cost: float = math.nan
    max_magnitude: float = math.nan
    v_hip: float = math.nan
    step_length: float = math.nan
    seconds: float = math.nan
    finished: str = ""
    worker: str = ""

    @classmethod
    def of_result(cls, result: dict[str, Any]) -> "Entry":
        """The entry of an item's result (the plain dict a sweep's worker returns)."""
        return cls(result["key"], dict(result["options"]), result["status"], result.get("reason", ""),
                   *(_number(result.get(k)) for k in ("cost", "max_magnitude", "v_hip", "step_length", "seconds")),
                   result.get("finished", ""), result.get("worker", ""))

    @property
    def stable(self) -> bool:
        return self.status == "ok"

    @property
    def speed(self) -> float:
        """The speed the item asked for, else its gait's [m/s]."""
        speed = self.options.get("speed")
        return self.v_hip if speed is None else float(speed)

    def row(self) -> dict[str, Any]:
        """Its index row: column -> value (None as '' or NaN)."""
        values = {**{k: self.options.get(k) for k in OPTION_COLUMNS}, "key": self.key, "status": self.status,
                  "reason": self.reason, "cost": self.cost, "max_magnitude": self.max_magnitude, "v_hip": self.v_hip,
                  "step_length_achieved": self.step_length, "seconds": self.seconds, "finished": self.finished,
                  "worker": self.worker}
        return {k: _cell(values[k], COLUMNS[k][0]) for k in COLUMNS}

    @classmethod
    def of_row(cls, row: dict[str, Any]) -> "Entry":
        options = {k: _option(row[k], COLUMNS[k][0]) for k in OPTION_COLUMNS}
        return cls(row["key"], options, row["status"], row["reason"], row["cost"], row["max_magnitude"],
                   row["v_hip"], row["step_length_achieved"], row["seconds"], row["finished"], row["worker"])


@dataclass(frozen=True)
class GaitRecord:
    """What a library holds of one gait.

    Attributes:
        gait_yaml: The gait as the optimize artifact stores it (``GaitSpec.to_dict``).
        fixed_point: Poincare fixed point (q, v) on the guard, or None when not computed.
        eigenvalues: Eigenvalues of the Poincare Jacobian (complex), or None.
    """

    gait_yaml: str
    fixed_point: np.ndarray | None
    eigenvalues: np.ndarray | None

    @classmethod
    def of_result(cls, result: dict[str, Any]) -> "GaitRecord | None":
        if not result.get("gait_yaml"):
            return None
        fixed = result.get("fixed_point")
        real, imag = result.get("eigenvalues_real"), result.get("eigenvalues_imag")
        return cls(result["gait_yaml"], None if fixed is None else np.asarray(fixed, dtype=float),
                   None if real is None else np.asarray(real, dtype=float) + 1j * np.asarray(imag, dtype=float))

    def spec(self) -> GaitSpec:
        return GaitSpec.from_dict(yaml.safe_load(self.gait_yaml))


@dataclass
class Library:
    """A library read from its file."""

    path: Path
    entries: list[Entry]

    @classmethod
    def read(cls, path: Path | str) -> "Library":
        with read_artifact(path, "library") as h5:
            return cls(Path(path), _read_index(h5))

    def gait(self, entry: Entry) -> GaitRecord:
        """The stored gait of an entry (ArtifactError when it has none)."""
        with read_artifact(self.path, "library") as h5:
            group = h5.get(f"gaits/{entry.key}")
            if group is None:
                raise ArtifactError(f"item {entry.key[:12]} ({entry.status}) has no gait", file=self.path)
            fixed = group["fixed_point"][()] if "fixed_point" in group else None
            eig = group["eigenvalues"][()] if "eigenvalues" in group else None
            return GaitRecord(str(group.attrs["gait_yaml"]), fixed, eig)

    def counts(self) -> dict[str, int]:
        """Number of entries per status (every status listed)."""
        return {s: sum(e.status == s for e in self.entries) for s in (*FINAL_STATUSES, "error")}

    def summary(self) -> dict[str, Any]:
        counts = self.counts()
        n = len(self.entries)
        return {"library": str(self.path), "items": n, "counts": counts,
                "stable_fraction": counts["ok"] / n if n else math.nan,
                "item_seconds": float(sum(e.seconds for e in self.entries if math.isfinite(e.seconds)))}

    def report(self) -> str:
        """Counts and the family x speed table."""
        s = self.summary()
        c = s["counts"]
        head = (f"{s['items']} items: {c['ok']} stable ({100 * s['stable_fraction']:.1f} %), {c['unstable']} unstable, "
                f"{c['infeasible']} infeasible, {c['failed']} failed, {c['error']} error; "
                f"{s['item_seconds']:.0f} s of item time") if s["items"] else "empty library"
        return "\n".join([head, *summary_table(self.entries)])


class LibraryWriter:
    """Appends item results to a library file, copy-on-write (see the module's docstring)."""

    def __init__(self, path: Path, entries: list[Entry], config: dict[str, Any], inputs: dict[str, Path]) -> None:
        self.path = path
        self.entries = entries
        self._rows = {e.key: k for k, e in enumerate(entries)}
        self._config = config
        self._inputs = {role: {"path": str(p), "sha256": sha256_of(p)} for role, p in inputs.items()}

    @classmethod
    def open(cls, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> "LibraryWriter":
        """The library at ``path`` for a sweep of ``config`` (a missing one is created by the first result)."""
        return cls(path, Library.read(path).entries if path.exists() else [], config, inputs)

    def done(self) -> set[str]:
        """Keys of the items already done (a final status)."""
        return {e.key for e in self.entries if e.status in FINAL_STATUSES}

    def add(self, results: Iterable[dict[str, Any]]) -> list[Entry]:
        """Write a batch of item results in one commit; an item's earlier row (an error) is replaced."""
        results = list(results)
        if not self.path.exists():
            with write_artifact(self.path, "library", config=self._config, inputs={}) as h5:
                _create_index(h5)
                h5.create_group("gaits")
        tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp.h5")
        shutil.copyfile(self.path, tmp)
        try:
            with h5py.File(tmp, "r+") as h5:
                added = [self._write(h5, result) for result in results]
                self._stamp(h5)
            with open(tmp, "rb+") as handle:
                os.fsync(handle.fileno())
            os.replace(tmp, self.path)
        finally:
            if tmp.exists():
                tmp.unlink()
        for entry in added:
            if entry.key in self._rows:
                self.entries[self._rows[entry.key]] = entry
            else:
                self._rows[entry.key] = len(self.entries)
                self.entries.append(entry)
        return added

    def _write(self, h5: h5py.File, result: dict[str, Any]) -> Entry:
        entry = Entry.of_result(result)
        index = h5["index"]
        row = self._rows.get(entry.key)
        if row is None:
            row = index["key"].shape[0]
            for name in COLUMNS:
                index[name].resize((row + 1,))
        for name, value in entry.row().items():
            index[name][row] = value
        gaits = h5["gaits"]
        if entry.key in gaits:
            del gaits[entry.key]
        record = GaitRecord.of_result(result)
        if record is not None:
            group = gaits.create_group(entry.key)
            group.attrs["gait_yaml"] = record.gait_yaml
            group.attrs["options_yaml"] = yaml.safe_dump(entry.options, sort_keys=False)
            group.attrs["stability_yaml"] = yaml.safe_dump(result.get("stability") or {}, sort_keys=False)
            for name in ("status", "cost", "max_magnitude", "v_hip"):
                group.attrs[name] = getattr(entry, name)
            if record.fixed_point is not None:
                group.create_dataset("fixed_point", data=record.fixed_point)
            if record.eigenvalues is not None:
                group.create_dataset("eigenvalues", data=record.eigenvalues)
                group.create_dataset("magnitudes", data=np.abs(record.eigenvalues))
        return entry

    def _stamp(self, h5: h5py.File) -> None:
        """Root attributes of the latest run: its configuration, every input so far, the time."""
        h5.attrs["inputs_json"] = json.dumps(artifact_inputs(h5) | self._inputs, sort_keys=True)
        h5.attrs["config_yaml"] = yaml.safe_dump(self._config, sort_keys=False)
        h5.attrs["command_line"] = " ".join(sys.argv)
        h5.attrs["updated"] = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _create_index(h5: h5py.File) -> None:
    index = h5.create_group("index")
    for name, (kind, unit, text) in COLUMNS.items():
        dtype = h5py.string_dtype() if kind is str else (np.int64 if kind is int else np.float64)
        ds = index.create_dataset(name, shape=(0,), maxshape=(None,), chunks=(256,), dtype=dtype)
        ds.attrs.update({"unit": unit, "description": text})


def _read_index(h5: h5py.File) -> list[Entry]:
    index = h5["index"]
    columns = {name: read_strings(index[name]) if kind is str else index[name][()].tolist()
               for name, (kind, _, _) in COLUMNS.items()}
    n = len(columns["key"])
    return [Entry.of_row({name: values[k] for name, values in columns.items()}) for k in range(n)]


def _number(value: Any) -> float:
    return math.nan if value is None else float(value)


def _cell(value: Any, kind: type) -> Any:
    """An option or result as an index cell: None is '' (strings) or NaN (numbers)."""
    if kind is str:
        return "" if value is None else str(value)
    if kind is int:
        return -1 if value is None else int(value)
    return math.nan if value is None else float(value)


def _option(value: Any, kind: type) -> Any:
    """An index cell back as an option value ('' and NaN are None)."""
    if kind is str:
        return value or None
    if kind is int:
        return None if value < 0 else int(value)
    return None if math.isnan(value) else float(value)


# -- families, the table -----------------------------------------------------------------------
def family_of(entry: Entry) -> tuple:
    """What a family of gaits shares: every option but the speed, the seed and the starts."""
    return tuple((k, entry.options.get(k)) for k in OPTION_COLUMNS if k not in NOT_FAMILY)


def varying_options(options: list[dict[str, Any]], exclude: tuple[str, ...] = NOT_FAMILY) -> list[str]:
    """Option names (but ``exclude``) whose values differ between option sets (the labels' parts);
    subject and outputs when none does."""
    names = [k for k in OPTION_COLUMNS if k not in exclude and len({repr(o.get(k)) for o in options}) > 1]
    return names or ["subject", "outputs"]


def options_label(options: dict[str, Any], names: list[str]) -> str:
    """Short label of an option set from the options that vary ('subject1 Y3 speed=1.05')."""
    parts = []
    for name in names:
        value = options.get(name)
        if name in ("subject", "fit", "robot") and value and Path(str(value)).suffix:
            parts.append(Path(str(value)).stem)
        elif name == "outputs":
            parts.append(str(value))
        else:
            parts.append(f"{name}={value}")
    return " ".join(parts) or "all"


def best_per_speed(entries: list[Entry]) -> dict[float, Entry]:
    """Per speed (rounded to 1 mm/s), the lowest-cost stable entry, else the first one."""
    best: dict[float, Entry] = {}
    for e in entries:
        speed = round(e.speed, 3) if math.isfinite(e.speed) else math.nan
        old = best.get(speed)
        if old is None or _rank(e) < _rank(old):
            best[speed] = e
    return best


def _rank(e: Entry) -> tuple:
    return (not e.stable, e.cost if math.isfinite(e.cost) else math.inf)


def summary_table(entries: list[Entry]) -> list[str]:
    """One row per family, one column per speed: 'cost |lambda|' of the best stable gait, else its status."""
    if not entries:
        return []
    names = varying_options([e.options for e in entries])
    families: dict[tuple, list[Entry]] = {}
    for e in entries:
        families.setdefault(family_of(e), []).append(e)
    speeds = sorted({round(e.speed, 3) for e in entries if math.isfinite(e.speed)})
    labels = {f: options_label(members[0].options, names) for f, members in families.items()}
    width = max(12, *(len(v) for v in labels.values())) + 2
    lines = [f"{'family':<{width}}" + "".join(f"{f'v = {v:g}':>20}" for v in speeds),
             f"{'':<{width}}" + "".join(f"{'cost  max|lambda|':>20}" for _ in speeds)]
    for fam, members in sorted(families.items(), key=lambda kv: labels[kv[0]]):
        best = best_per_speed(members)
        cells = []
        for v in speeds:
            e = best.get(v)
            if e is None:
                cells.append(f"{'-':>20}")
            elif e.stable:
                cells.append(f"{e.cost:>9.3f}  {e.max_magnitude:>9.2e}")
            elif e.status == "unstable":
                cells.append(f"{'unstable ' + format(e.max_magnitude, '.3f'):>20}")
            else:
                cells.append(f"{e.status:>20}")
        lines.append(f"{labels[fam]:<{width}}" + "".join(cells))
    return lines


# -- hzd library --------------------------------------------------------------------------------
@dataclass
class LibraryConfig:
    """Options of ``hzd library``."""

    library: Path = setting(help="Library written by hzd sweep.", positional=True, metavar="LIBRARY.h5")
    speed: float | None = setting(None, "Requested hip velocity [m/s]: pick or interpolate a stable gait for it.")
    subject: str | None = setting(None, "Only gaits of this subject (its file, or the file's stem).")
    outputs: str | None = setting(None, "Only gaits of this output combination (Y1..Y6).")
    robot: str | None = setting(None, "Only gaits of this robot.")
    verify: bool = setting(False, "Check an interpolated gait's dominant eigenvalue against a perturbed simulation "
                           "too (hzd stability --verify).")
    output: Path | None = setting(None, "Folder of the gait YAML, its stability artifact and the figure "
                                  "[default: out/library/<library stem>].", short="-o", metavar="DIR")
    dpi: int = setting(150, "Resolution of the figure [dots per inch].")


@dataclass
class Selection:
    """The gait chosen for a requested speed.

    Attributes:
        speed: Requested hip velocity [m/s].
        kind: ``exact`` (a library gait at that speed), ``interpolated`` or ``nearest``.
        entries: The library entries used (one, or the two neighbours).
        weight: Interpolation weight w of the upper neighbour (x = (1 - w) x_lo + w x_hi).
        gait_file: The gait YAML written.
        check: Stability of an interpolated gait (None otherwise).
        residuals: max |(C1)| and max |(C2)| of an interpolated gait (PHZD holds only approximately).
        note: Why an interpolation was not taken, when it was not.
    """

    speed: float
    kind: str
    entries: list[Entry]
    weight: float
    gait_file: Path
    check: StabilityStageResult | None = None
    residuals: dict[str, float] = field(default_factory=dict)
    note: str = ""

    @property
    def stable(self) -> bool:
        return self.check.result.stable if self.check else all(e.stable for e in self.entries)

    @property
    def max_magnitude(self) -> float:
        if self.check:
            return float(np.max(self.check.result.magnitudes))
        return self.entries[0].max_magnitude

    def summary(self) -> dict[str, Any]:
        return {"speed": self.speed, "kind": self.kind, "keys": [e.key for e in self.entries],
                "neighbour_speeds": [e.v_hip for e in self.entries], "weight": self.weight,
                "gait": str(self.gait_file), "stable": self.stable, "max_magnitude": self.max_magnitude,
                "residuals": self.residuals, "note": self.note,
                "stability_artifact": str(self.check.artifact) if self.check else None}

    def report(self, names: list[str]) -> str:
        first = self.entries[0]
        label = options_label(first.options, names)
        if self.kind == "interpolated":
            lo, hi = self.entries
            r = self.check.result
            lines = [f"v = {self.speed:g} m/s: interpolated between {label} at v = {lo.v_hip:g} (cost {lo.cost:.3f}) "
                     f"and v = {hi.v_hip:g} (cost {hi.cost:.3f}), w = {self.weight:.3f}",
                     f"  PHZD residuals of the interpolated gait: (C1) {self.residuals['C1']:.2e}, "
                     f"(C2) {self.residuals['C2']:.2e}",
                     f"  checked: {'STABLE' if r.stable else 'UNSTABLE'}, max |lambda| {np.max(r.magnitudes):.4f} "
                     f"({self.check.seconds:.1f} s); stability artifact {self.check.artifact}"]
            if self.check.contraction is not None:
                lines.append(f"  a simulation perturbed along the dominant eigenvector contracts by "
                             f"{self.check.contraction:.4f} per step")
        else:
            lines = [f"v = {self.speed:g} m/s: {'the' if self.kind == 'exact' else 'nearest'} stable gait {label} at "
                     f"v = {first.v_hip:g} m/s, cost {first.cost:.3f}, max |lambda| {first.max_magnitude:.4f}"]
        if self.note:
            lines.append(f"  {self.note}")
        return "\n".join(lines + [f"  gait: {self.gait_file}"])


@dataclass
class LibraryResult:
    """Result of ``hzd library``: the table, the figure and the gait picked."""

    library: Library
    entries: list[Entry]
    figure: Path
    selection: Selection | None = None

    def summary(self) -> dict[str, Any]:
        return {"stage": "library", **Library(self.library.path, self.entries).summary(), "figure": str(self.figure),
                "selection": self.selection.summary() if self.selection else None}

    def report(self) -> str:
        lines = [Library(self.library.path, self.entries).report(), f"figure: {self.figure}"]
        if self.selection:
            names = varying_options([e.options for e in self.library.entries])
            lines.append(self.selection.report(list(dict.fromkeys(["subject", "outputs", *names]))))
        return "\n".join(lines)


def run_library(config: LibraryConfig) -> LibraryResult:
    """The ``hzd library`` command: table, figure and, for a speed, the gait picked and checked."""
    library = Library.read(config.library)
    entries = _filtered(library.entries, config)
    out = config.output or Path("out") / "library" / Path(config.library).stem
    selection = None
    if config.speed is not None:
        selection = select(library, entries, config.speed, out, verify=config.verify)
    figure = speed_figure(entries, out / "library.png", config.dpi, selection)
    return LibraryResult(library, entries, figure, selection)


def _filtered(entries: list[Entry], config: LibraryConfig) -> list[Entry]:
    keep = [e for e in entries
            if (config.subject is None or config.subject in (e.options["subject"],
                                                               Path(str(e.options["subject"])).stem))
            and (config.outputs is None or e.options["outputs"].upper() == config.outputs.upper())
            and (config.robot is None or e.options["robot"] == config.robot)]
    if not keep:
        raise ConfigError(f"no item of the library matches (of {len(entries)})", key="--subject/--outputs/--robot",
                          hint="hzd library LIBRARY.h5 without filters lists the families")
    return keep


def select(library: Library, entries: list[Entry], speed: float, out: Path, *, verify: bool) -> Selection:
    """The stable gait at ``speed``; else interpolated between stable neighbours and checked; else the nearest."""
    stable = [e for e in entries if e.stable and math.isfinite(e.v_hip)]
    if not stable:
        raise HzdError("the library holds no stable gait" + (" matching the filters" if len(entries) <
                                                                len(library.entries) else ""))
    exact = [e for e in stable if abs(e.v_hip - speed) <= 5e-4]
    if exact:
        best = min(exact, key=_rank)
        return Selection(speed, "exact", [best], 0.0, write_gait_yaml(library, best, out))
    note = ""
    for lo, hi, w in brackets(stable, speed)[:MAX_INTERPOLATIONS]:
        selection = interpolate(library, lo, hi, w, speed, out, verify=verify)
        if selection.stable:
            return selection
        note = (f"the gait interpolated between v = {lo.v_hip:g} and {hi.v_hip:g} is not stable (max |lambda| "
                f"{selection.max_magnitude:.3f}); ")
    nearest = min(stable, key=lambda e: (abs(e.v_hip - speed), _rank(e)))
    if not note:
        note = "no two stable gaits of one family bracket this speed; "
    return Selection(speed, "nearest", [nearest], 0.0, write_gait_yaml(library, nearest, out),
                     note=note + "the nearest stable gait is given instead")


def brackets(stable: list[Entry], speed: float) -> list[tuple[Entry, Entry, float]]:
    """Stable neighbours (lo, hi, w) of one family with v_lo < speed < v_hi, best first (lowest
    interpolated cost, then narrowest bracket)."""
    families: dict[tuple, list[Entry]] = {}
    for e in stable:
        families.setdefault(family_of(e), []).append(e)
    found = []
    for members in families.values():
        best = sorted(best_per_speed(members).values(), key=lambda e: e.v_hip)
        for lo, hi in zip(best, best[1:]):
            if lo.v_hip < speed < hi.v_hip:
                w = (speed - lo.v_hip) / (hi.v_hip - lo.v_hip)
                found.append(((1 - w) * lo.cost + w * hi.cost, hi.v_hip - lo.v_hip, lo, hi, w))
    return [(lo, hi, w) for *_, lo, hi, w in sorted(found, key=lambda t: t[:2])]


def interpolate(library: Library, lo: Entry, hi: Entry, w: float, speed: float, out: Path, *,
                verify: bool) -> Selection:
    """Parameters (1 - w) x_lo + w x_hi written as a gait YAML and checked by the stability stage."""
    a, b = library.gait(lo).spec(), library.gait(hi).spec()
    if (a.gait.outputs, a.gait.functions, a.gait.velocity_output) != (b.gait.outputs, b.gait.functions,
                                                                      b.gait.velocity_output):
        raise HzdError(f"{library.path}: gaits {lo.key[:12]} and {hi.key[:12]} have different outputs; "
                       "they cannot be interpolated")
    x = (1.0 - w) * a.gait.vector() + w * b.gait.vector()
    gait = a.gait.with_vector(x).with_tau_offset(None)
    path = out / f"gait_v{speed:.3f}.yaml"
    _write_yaml(path, lo, gait.to_dict(), a.epsilon, a.y1_gain, None,
                f"interpolated (w = {w:.4f}) between library gaits {lo.key[:12]} (v = {lo.v_hip:g}) and "
                f"{hi.key[:12]} (v = {hi.v_hip:g}) of {library.path}")
    check = run_stability(StabilityConfig(gait=path, verify=verify, output=path.with_suffix(".stability.h5")))
    point = PHZDConstraints(check.loop.system).point(check.loop.gait)
    residuals = {"C1": float(np.max(np.abs(point.c1))), "C2": float(np.max(np.abs(point.c2)))}
    return Selection(speed, "interpolated", [lo, hi], w, path, check, residuals)


def write_gait_yaml(library: Library, entry: Entry, out: Path) -> Path:
    """A library gait as a gait YAML (its fixed point as the initial state)."""
    record = library.gait(entry)
    spec = record.spec()
    path = out / f"gait_v{entry.v_hip:.3f}.yaml"
    state = record.fixed_point if record.fixed_point is not None else spec.initial_state
    _write_yaml(path, entry, spec.gait.to_dict(), spec.epsilon, spec.y1_gain, state,
                f"library gait {entry.key[:12]} of {library.path}")
    return path


def _write_yaml(path: Path, entry: Entry, gait: dict[str, Any], epsilon: float, y1_gain: float | None,
                state: np.ndarray | None, origin: str) -> None:
    """A gait YAML (the format of :mod:`hzd_cli.io.gait_file`) for an entry's robot and subject."""
    o = entry.options
    data = {"robot": o["robot"], "subject": o["subject"], **({"params": o["params"]} if o.get("params") else {}),
            "placement": o["placement"], "actuation": o["actuation"], "epsilon": float(epsilon),
            **({"y1_gain": float(y1_gain)} if y1_gain is not None else {}), **gait}
    if state is not None:
        half = len(state) // 2
        data["initial_state"] = {"q": state[:half].tolist(), "v": state[half:].tolist()}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"# {origin}\n" + yaml.safe_dump(data, sort_keys=False))


@paper_style
def speed_figure(entries: list[Entry], path: Path, dpi: int, selection: Selection | None = None) -> Path:
    """Cost (11) and max |eigenvalue| against hip velocity, one line per family, coloured by combination."""
    fig = new_figure(8.0, 3.4)
    cost_ax, eig_ax = fig.subplots(1, 2)
    combos = sorted({str(e.options["outputs"]) for e in entries})
    colours = {c: f"C{k % 10}" for k, c in enumerate(combos)}
    families: dict[tuple, list[Entry]] = {}
    for e in entries:
        families.setdefault(family_of(e), []).append(e)
    for members in families.values():
        best = sorted((e for e in best_per_speed(members).values() if math.isfinite(e.v_hip)), key=lambda e: e.v_hip)
        colour = colours[str(members[0].options["outputs"])]
        ok = [e for e in best if e.stable]
        for ax, attr in ((cost_ax, "cost"), (eig_ax, "max_magnitude")):
            ax.plot([e.v_hip for e in ok], [getattr(e, attr) for e in ok], "o-", color=colour, ms=3, lw=0.8,
                    alpha=0.7)
            bad = [e for e in best if e.status == "unstable"]
            ax.plot([e.v_hip for e in bad], [getattr(e, attr) for e in bad], "x", color="#c8402a", ms=6)
    if selection is not None:
        cost_ax.axvline(selection.speed, color="#333333", ls="--", lw=0.8)
        eig_ax.axvline(selection.speed, color="#333333", ls="--", lw=0.8)
        eig_ax.plot([selection.speed], [selection.max_magnitude], "*", color="#333333", ms=11,
                    label=f"{selection.kind} gait")
        eig_ax.legend(loc="lower right")
    eig_ax.axhline(1.0, color="#c8402a", lw=0.8)
    eig_ax.set_yscale("log")
    cost_ax.set(xlabel="hip velocity $v_{hip}$ [m/s]", ylabel="cost (11)", title="cost of the stable gaits")
    eig_ax.set(xlabel="hip velocity $v_{hip}$ [m/s]", ylabel=r"max $|\lambda|$",
               title="largest Poincare eigenvalue (1: unstable)")
    for c in combos:
        cost_ax.plot([], [], "o-", color=colours[c], ms=3, lw=0.8, label=c)
    cost_ax.legend(loc="best", ncols=min(3, len(combos)))
    return save(fig, path, dpi)
