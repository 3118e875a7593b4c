"""OpenSim ``.mot`` and ``.sto`` tables: ground reaction forces and inverse-kinematics angles.

Layout (OpenSim's Storage files): header lines up to ``endheader`` (``key=value`` lines
such as ``nRows``, ``nColumns``, ``inDegrees=yes``, and free text), one line of column
names starting with ``time``, then one row of numbers per sample, separated by tabs or
blanks. Times are in [s] on the file's own clock (an IK file may start at 0.4 s);
forces in [N], positions in [m]; rotational coordinates in degrees when the header
says ``inDegrees=yes`` (or, in older files, "Angles are in degrees" or a "SIMM Motion
File Header", whose angles are degrees), in radians with ``inDegrees=no``.

* GRF files: each vertical force column ``<name>force_vy`` (OpenSim's Y is vertical),
  e.g. ``ground_force_vy``, ``1_ground_force_vy``, is one "plate" (one foot's force);
* IK files: the coordinates by name (:mod:`hzd_cli.human.opensim_angles`).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.time_grid import uniform_time
from hzd_cli.human.trials import ForceTrial, OpenSimTable
from hzd_cli.io.lab.text_table import read_lines

_VERTICAL_FORCE = re.compile(r"(.*)force_vy$")


def read_opensim_table(path: Path) -> OpenSimTable:
    """Read a ``.mot`` or ``.sto`` file (see module docstring).

    Raises:
        InputDataError: no ``endheader``, no ``time`` column, a cell that is not a number,
            or a row of the wrong length.
    """
    lines = read_lines(path)
    end = next((i for i, line in enumerate(lines) if line.strip().lower() == "endheader"), None)
    if end is None:
        raise InputDataError("no 'endheader' line: not an OpenSim .mot/.sto file", file=path, row=1)
    header = [line.strip() for line in lines[:end]]
    names_at = next((i for i in range(end + 1, len(lines)) if lines[i].strip()), None)
    if names_at is None or lines[names_at].split()[0].lower() != "time":
        raise InputDataError("the line after 'endheader' must name the columns, starting with 'time'",
                             file=path, row=end + 2)
    names = lines[names_at].split()
    rows = [line.split() for line in lines[names_at + 1:] if line.strip()]
    first = names_at + 2
    values = np.array([_row(path, r, names, first + i) for i, r in enumerate(rows)]) if rows else None
    if values is None or len(values) < 2:
        raise InputDataError("has fewer than two data rows", file=path, row=first)
    return OpenSimTable(path, {n: values[:, j] for j, n in enumerate(names)}, _in_degrees(header), first)


def read_grf(path: Path) -> ForceTrial:
    """The vertical forces of an OpenSim GRF file, one 'plate' per ``*force_vy`` column.

    Raises:
        InputDataError: no such column, or times off a uniform grid.
    """
    table = read_opensim_table(path)
    plates = [(m.group(1).rstrip("_") or "ground", name) for name in table.columns
              if (m := _VERTICAL_FORCE.match(name))]
    if not plates:
        raise InputDataError("no vertical force column ('ground_force_vy', '1_ground_force_vy', ...)",
                             file=path, row=table.first_line - 1)
    t = table.column("time")
    time, rate = uniform_time(path, t, table.first_line, "time")
    vertical = np.column_stack([table.columns[name] for _, name in plates])
    return ForceTrial(path, time, rate, vertical, [label for label, _ in plates], start=float(t[0]))


def _row(path: Path, fields: list[str], names: list[str], line: int) -> list[float]:
    if len(fields) != len(names):
        raise InputDataError(f"has {len(fields)} fields, the header names {len(names)} columns", file=path, row=line)
    try:
        values = [float(f) for f in fields]
    except ValueError:
        bad = next(j for j, f in enumerate(fields) if not _is_number(f))
        raise InputDataError(f"{fields[bad]!r} is not a number", file=path, row=line, column=names[bad]) from None
    if not np.all(np.isfinite(values)):
        bad = int(np.flatnonzero(~np.isfinite(values))[0])
        raise InputDataError(f"{fields[bad]!r} is not a finite number", file=path, row=line, column=names[bad])
    return values


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _in_degrees(header: list[str]) -> bool | None:
    for line in header:
        key, _, value = line.partition("=")
        if key.strip().lower() == "indegrees":
            return value.strip().lower() in ("yes", "true", "1")
    text = " ".join(header).lower()
    if "in degrees" in text or "simm motion file header" in text:
        return True
    if "in radians" in text:
        return False
    return None
