"""Readers of marker trials: Fukuchi et al. 2018 ``.txt`` and BMClab / Cortex ``.trc``.

Both return a :class:`MarkerTrial` in SI units: time in [s] from 0, positions in [m] in
the lab frame of the file (Y vertical in both datasets). Markers whose columns are
empty in every row (declared virtual markers of some TRC exports) are left out; gaps
in the other markers stay NaN and are reported only if the marker is needed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.time_grid import uniform_time
from hzd_cli.human.trials import MarkerTrial
from hzd_cli.io.lab.text_table import parse_rows, read_lines, split_fields

_UNITS = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}


def read_marker_trial(path: Path | str, vertical: str | None = None) -> MarkerTrial:
    """Read a marker trial; ``.trc`` is a TRC file, ``.c3d`` a C3D file, anything else a Fukuchi ``.txt``.

    Args:
        path: The file.
        vertical: Its vertical axis (``"Z"``, ``"-Y"``, ...; :mod:`hzd_cli.human.lab_axes`) if
            not the format's (Y for text files, POINT:Y_SCREEN for C3D); positions are
            returned with Y vertical.

    Raises:
        InputDataError: an OpenSim ``.mot``/``.sto`` file (angles or forces, not markers).
    """
    p = Path(path)
    if p.suffix.lower() in (".mot", ".sto"):
        raise InputDataError("an OpenSim .mot/.sto file holds joint angles or forces, not marker positions",
                             file=p, hint="inverse-kinematics angles: add --angles opensim; ground reaction "
                                          "forces: give the file with --forces")
    if p.suffix.lower() == ".c3d":
        from hzd_cli.io.lab.c3d_file import (
            read_c3d_markers,  # the C3D library loads only when needed
        )
        return read_c3d_markers(p, vertical)
    trial = read_trc(p) if p.suffix.lower() == ".trc" else read_fukuchi_markers(p)
    if vertical:
        from hzd_cli.human.lab_axes import parse_axis, rotate_trial_markers
        trial.markers = rotate_trial_markers(trial.markers, parse_axis(vertical, p))
    return trial


def read_fukuchi_markers(path: Path) -> MarkerTrial:
    """Read a Fukuchi et al. 2018 marker file (``WBDSxxwalkO01Cmkr.txt``).

    Layout: one tab-separated header row ``Time`` then ``<marker>X <marker>Y <marker>Z``
    per marker, then numbers only; time in [s], positions in [mm].
    """
    lines = read_lines(path)
    names = split_fields(lines[0])
    if not names or names[0] != "Time":
        raise InputDataError(f"the first column is {names[0]!r}, expected 'Time'", file=path, row=1,
                             hint="a Fukuchi marker file starts with the header 'Time<TAB>R.ASISX...'")
    values, first = parse_rows(path, lines[1:], 2, names)
    time, rate = uniform_time(path, values[:, 0], first, "Time")
    markers = _group_xyz(path, names[1:], values[:, 1:], 1e-3, header_line=1)
    return MarkerTrial(path, time, rate, markers, first)


def read_trc(path: Path) -> MarkerTrial:
    """Read a TRC file (``PathFileType 4 (X/Y/Z)``, as exported by Cortex).

    Layout: row 1 file type and original path, rows 2-3 keys and values (DataRate,
    Units, ...), row 4 ``Frame# Time`` and the marker names (one per three columns),
    row 5 the X1/Y1/Z1 labels, optional blank lines, then one row per frame.
    """
    lines = read_lines(path)
    if len(lines) < 6 or not lines[0].startswith("PathFileType"):
        raise InputDataError("not a TRC file: line 1 must start with 'PathFileType'", file=path, row=1)
    header = dict(zip(split_fields(lines[1]), split_fields(lines[2])))
    rate = _header_number(path, header, "DataRate")
    units = header.get("Units", "mm")
    if units not in _UNITS:
        raise InputDataError(f"unknown Units {units!r}", file=path, row=3, column="Units",
                             hint=f"known units: {', '.join(_UNITS)}")
    fields = split_fields(lines[3])
    if fields[:2] != ["Frame#", "Time"]:
        raise InputDataError("line 4 must start with 'Frame#' and 'Time'", file=path, row=4)
    marker_names = fields[2::3]
    while marker_names and not marker_names[-1]:
        marker_names.pop()
    first = 6
    while first - 1 < len(lines) and not lines[first - 1].strip():
        first += 1
    columns = ["Frame#", "Time"] + [f"{m}{axis}" for m in marker_names for axis in "XYZ"]
    values, first = parse_rows(path, lines[first - 1:], first, columns)
    time, rate = uniform_time(path, values[:, 1], first, "Time", declared_rate=rate)
    markers = _group_xyz(path, columns[2:], values[:, 2:], _UNITS[units], header_line=4)
    origin = split_fields(lines[0])[-1]
    return MarkerTrial(path, time, rate, markers, first, origin)


def _header_number(path: Path, header: dict[str, str], key: str) -> float:
    try:
        value = float(header[key])
    except KeyError:
        raise InputDataError(f"header key '{key}' is missing", file=path, row=2, column=key) from None
    except ValueError:
        raise InputDataError(f"{header[key]!r} is not a number", file=path, row=3, column=key) from None
    if not value > 0:
        raise InputDataError(f"must be positive, got {value:g}", file=path, row=3, column=key)
    return value


def _group_xyz(path: Path, columns: list[str], values: np.ndarray, scale: float,
               header_line: int) -> dict[str, np.ndarray]:
    """Group ``<name>X <name>Y <name>Z`` columns into (N, 3) arrays in [m]; drop empty markers."""
    markers: dict[str, np.ndarray] = {}
    for k in range(0, len(columns), 3):
        triple = columns[k:k + 3]
        name = triple[0][:-1]
        if [c[-1:] for c in triple] != ["X", "Y", "Z"] or any(c[:-1] != name for c in triple):
            raise InputDataError(f"expected the three columns {name}X, {name}Y, {name}Z here, found "
                                 f"{', '.join(triple)}", file=path, row=header_line, column=triple[0],
                                 hint="every marker needs its X, Y and Z columns side by side")
        xyz = values[:, k:k + 3] * scale
        if np.isnan(xyz).all():
            continue
        if name in markers:
            raise InputDataError(f"marker '{name}' appears twice", file=path, row=header_line, column=name)
        markers[name] = xyz
    return markers
