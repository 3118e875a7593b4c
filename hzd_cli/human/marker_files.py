"""Readers of marker trials: Fukuchi et al. 2018 ``.txt`` and BMClab / Cortex ``.trc``.

Both return a :class:`MarkerTrial` in SI units: time in [s] from 0, positions in [m] in
the lab frame of the file (Y vertical in both datasets). Markers whose columns are
empty in every row (declared virtual markers of some TRC exports) are left out; gaps
in the other markers stay NaN and are reported only if the marker is needed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.text_table import parse_rows, read_lines, split_fields

#: Largest difference between a file's Time column and the uniform grid it implies, in
#: [s]: the files print times to the millisecond.
TIME_TOLERANCE_S = 0.0005 + 1e-6
_UNITS = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}


@dataclass
class MarkerTrial:
    """One motion-capture trial.

    Attributes:
        path: The file it was read from.
        time: Frame times from 0, shape (N,), [s], uniform at ``rate``.
        rate: Sampling rate in [Hz].
        markers: Marker name -> positions, shape (N, 3), [m], lab frame, NaN in gaps.
        first_line: 1-based line of frame 0 in the file (line of frame i = first_line + i).
        origin: Original file path named in a TRC header ('' for other formats).
        start: Time of frame 0 on the file's own clock in [s] (0 unless the file's time
            starts later or the trial was cut), to align force files.
    """

    path: Path
    time: np.ndarray
    rate: float
    markers: dict[str, np.ndarray]
    first_line: int
    origin: str = ""
    start: float = 0.0

    @property
    def frames(self) -> int:
        """Number of frames N."""
        return len(self.time)

    @property
    def duration(self) -> float:
        """Time of the last frame in [s]."""
        return float(self.time[-1])


def read_marker_trial(path: Path | str, vertical: str | None = None) -> MarkerTrial:
    """Read a marker trial; ``.trc`` is a TRC file, ``.c3d`` a C3D file, anything else a Fukuchi ``.txt``.

    Args:
        path: The file.
        vertical: Its vertical axis (``"Z"``, ``"-Y"``, ...; :mod:`hzd_cli.human.lab_axes`) if
            not the format's (Y for text files, POINT:Y_SCREEN for C3D); positions are
            returned with Y vertical.
    """
    p = Path(path)
    if p.suffix.lower() == ".c3d":
        from hzd_cli.human.c3d_file import (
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


def uniform_time(path: Path, t: np.ndarray, first_line: int, column: str,
                 declared_rate: float | None = None) -> tuple[np.ndarray, float]:
    """Check a time column and return the uniform time grid from 0 and its rate.

    Args:
        path: The file (for messages).
        t: The time column, shape (N,), [s].
        first_line: 1-based line of ``t[0]``.
        column: Name of the time column.
        declared_rate: Rate stated in the file header in [Hz], if any; otherwise the
            integer rate that reproduces the column (or the exact mean rate) is used.

    Returns:
        ``(arange(N) / rate, rate)``.
    """
    if np.isnan(t).any():
        k = int(np.flatnonzero(np.isnan(t))[0])
        raise InputDataError("the time cell is empty", file=path, row=first_line + k, column=column)
    if len(t) < 2:
        raise InputDataError(f"has only {len(t)} frame; no heel strike can be detected", file=path,
                             hint="the trial must hold at least one step of walking")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        raise InputDataError("time does not increase", file=path, row=first_line + int(bad[0]) + 1,
                             column=column)
    frames = np.arange(len(t))
    best = min(_candidate_rates(t, declared_rate), key=lambda r: np.abs(t - t[0] - frames / r).max())
    deviation = np.abs(t - t[0] - frames / best)
    if deviation.max() <= TIME_TOLERANCE_S:
        return frames / best, best
    k = int(np.argmax(deviation))
    raise InputDataError(f"time {t[k]:g} s is off the uniform grid at {best:g} Hz by {deviation[k] * 1e3:.1f} ms",
                         file=path, row=first_line + k, column=column,
                         hint="the readers need uniformly sampled frames without dropped rows")


def _candidate_rates(t: np.ndarray, declared_rate: float | None) -> list[float]:
    """The declared rate, or the integer rates compatible with a time column printed to
    the millisecond (and the exact mean rate as a last resort), in [Hz]."""
    if declared_rate:
        return [declared_rate]
    span = t[-1] - t[0]
    mean_rate = (len(t) - 1) / span
    spread = mean_rate * 2 * TIME_TOLERANCE_S / span
    integers = range(int(np.floor(mean_rate - spread)), int(np.ceil(mean_rate + spread)) + 1)
    return [float(r) for r in integers if r > 0] + [mean_rate]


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
