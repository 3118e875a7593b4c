"""The library file: the HDF5 artifact ``hzd sweep`` fills and ``hzd library`` reads.

A library is an artifact of kind ``library`` (root attributes as every artifact, see
:mod:`hzd_cli.io.artifact`; ``config_yaml`` is the resolved sweep of the latest run,
``inputs_json`` every input file of every run, and ``updated`` the time of the last
result written). Its layout:

=====================================  ================================================
``index/<column>`` (N,)                one row per item, in the order the results came
                                       in; every column a dataset with attrs ``unit``
                                       and ``description`` (see :data:`~.entry.COLUMNS`)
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

A library's summary (:meth:`Library.report`) is its counts per status and the family x
speed table of :mod:`~hzd_cli.pipelines.library.families`.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import sys
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ArtifactError
from hzd_cli.io.artifact import (
    artifact_inputs,
    read_artifact,
    read_strings,
    sha256_of,
    utc_timestamp,
    write_artifact,
)
from hzd_cli.io.checksums import stamp
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.pipelines.library.entry import COLUMNS, FINAL_STATUSES, Entry
from hzd_cli.pipelines.library.families import summary_table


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
        added = self._commit(results)
        for entry in added:
            if entry.key in self._rows:
                self.entries[self._rows[entry.key]] = entry
            else:
                self._rows[entry.key] = len(self.entries)
                self.entries.append(entry)
        return added

    def _commit(self, results: list[dict[str, Any]]) -> list[Entry]:
        """Write the results into a copy of the file and rename it over the file."""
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
        return added

    def _write(self, h5: h5py.File, result: dict[str, Any]) -> Entry:
        """One result: its index row (the item's earlier row, if any) and its gait group."""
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
            _write_gait(gaits.create_group(entry.key), entry, record, result.get("stability") or {})
        return entry

    def _stamp(self, h5: h5py.File) -> None:
        """Root attributes of the latest run: its configuration, every input so far, the time."""
        h5.attrs["inputs_json"] = json.dumps(artifact_inputs(h5) | self._inputs, sort_keys=True)
        h5.attrs["config_yaml"] = yaml.safe_dump(self._config, sort_keys=False)
        h5.attrs["command_line"] = " ".join(sys.argv)
        h5.attrs["updated"] = utc_timestamp()
        stamp(h5)


def _write_gait(group: h5py.Group, entry: Entry, record: GaitRecord, stability: dict[str, Any]) -> None:
    """A gait's group ``gaits/<key>`` (the module's docstring)."""
    group.attrs["gait_yaml"] = record.gait_yaml
    group.attrs["options_yaml"] = yaml.safe_dump(entry.options, sort_keys=False)
    group.attrs["stability_yaml"] = yaml.safe_dump(stability, sort_keys=False)
    for name in ("status", "cost", "max_magnitude", "v_hip"):
        group.attrs[name] = getattr(entry, name)
    if record.fixed_point is not None:
        group.create_dataset("fixed_point", data=record.fixed_point)
    if record.eigenvalues is not None:
        group.create_dataset("eigenvalues", data=record.eigenvalues)
        group.create_dataset("magnitudes", data=np.abs(record.eigenvalues))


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

