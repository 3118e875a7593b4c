"""One row of a library's index: an item's optimize-phzd options and its outcome.

:class:`Entry` is what :mod:`~hzd_cli.pipelines.library.library_file` stores per item, one
cell per column of :data:`COLUMNS`; a cell cannot be None, so an unset option is '' (text),
-1 (whole numbers) or NaN (numbers), and reads back as None. Kept apart from the file so
that the families and the selection work on entries without the HDF5 layer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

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
