"""Readers of force-plate files: Fukuchi et al. 2018 ``*grf.txt`` and BMClab ``.forces``.

Only the vertical force of each plate is kept (it is all the heel-strike detection
needs): ``Fy<k>`` in Fukuchi files, ``FY<k>`` in BMClab files, in [N]. Both files start
with the marker trial they belong to; a Fukuchi file has no rate, so its rate is the
one that makes it span the marker trial (300 Hz for 748 samples beside 374 frames at
150 Hz).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.time_grid import uniform_time
from hzd_cli.human.trials import ForceTrial, MarkerTrial
from hzd_cli.io.lab.text_table import parse_rows, read_lines, split_fields

#: Largest mismatch between the durations of a force file and its marker trial, in
#: marker frames.
MAX_SPAN_MISMATCH_FRAMES = 2


def read_force_trial(path: Path | str, markers: MarkerTrial) -> ForceTrial:
    """Read the force file of a marker trial (``.forces`` = BMClab, otherwise Fukuchi)."""
    p = Path(path)
    forces = read_bmclab_forces(p) if p.suffix.lower() == ".forces" else read_fukuchi_grf(p, markers)
    mismatch = abs(forces.time[-1] - markers.duration) * markers.rate
    if mismatch > MAX_SPAN_MISMATCH_FRAMES:
        raise InputDataError(f"lasts {forces.time[-1]:.3f} s but its marker trial {markers.path.name} lasts "
                             f"{markers.duration:.3f} s", file=p,
                             hint="pass the force file recorded together with the marker trial")
    return forces


def read_fukuchi_grf(path: Path, markers: MarkerTrial) -> ForceTrial:
    """Read a Fukuchi ``*grf.txt`` file: ``Time`` (sample index 1..M) then, per plate k,
    ``Fxk Fyk Fzk COPxk COPyk COPzk Tyk``; the rate is M / (marker frames) x marker rate."""
    lines = read_lines(path)
    names = split_fields(lines[0])
    if not names or names[0] != "Time":
        raise InputDataError(f"the first column is {names[0]!r}, expected 'Time'", file=path, row=1)
    values, first = parse_rows(path, lines[1:], 2, names)
    index = values[:, 0]
    count = len(index)
    if np.array_equal(index, np.arange(index[0], index[0] + count)):
        rate = markers.rate * count / markers.frames
        time = np.arange(count) / rate
    else:
        time, rate = uniform_time(path, index, first, "Time")
    return ForceTrial(path, time, rate, *_vertical(path, names, values, "Fy", first, header_line=1))


def read_bmclab_forces(path: Path) -> ForceTrial:
    """Read a BMClab ``.forces`` file: 4 ``key=value`` lines (``SampleRate``, ...), the
    header ``#Sample FX1 FY1 FZ1 X1 Y1 Z1 MZ1 ...``, then one row per sample."""
    lines = read_lines(path)
    meta = dict(line.split("=", 1) for line in lines[:5] if "=" in line)
    try:
        rate = float(meta["SampleRate"])
    except (KeyError, ValueError):
        raise InputDataError("no valid 'SampleRate=' line in the first lines", file=path, row=3,
                             column="SampleRate") from None
    header_line = next((i + 1 for i, line in enumerate(lines[:10]) if line.startswith("#Sample")), None)
    if header_line is None:
        raise InputDataError("no '#Sample' header line", file=path, row=5)
    names = split_fields(lines[header_line - 1])
    values, first = parse_rows(path, lines[header_line:], header_line + 1, names)
    time = (values[:, 0] - values[0, 0]) / rate
    if not np.allclose(np.diff(values[:, 0]), 1.0):
        k = int(np.flatnonzero(~np.isclose(np.diff(values[:, 0]), 1.0))[0]) + 1
        raise InputDataError("sample numbers must increase by 1", file=path, row=first + k, column="#Sample")
    return ForceTrial(path, time, rate, *_vertical(path, names, values, "FY", first, header_line))


def _vertical(path: Path, names: list[str], values: np.ndarray, prefix: str, first_line: int,
              header_line: int) -> tuple[np.ndarray, list[str]]:
    """The vertical-force columns ``<prefix><k>`` sorted by plate number k."""
    found = sorted((int(m.group(1)), j) for j, n in enumerate(names) if (m := re.fullmatch(prefix + r"(\d+)", n)))
    if not found:
        raise InputDataError(f"no vertical force column ('{prefix}1', '{prefix}2', ...)", file=path,
                             row=header_line)
    vertical = values[:, [j for _, j in found]]
    if np.isnan(vertical).any():
        i, j = np.argwhere(np.isnan(vertical))[0]
        raise InputDataError("the force cell is empty", file=path, row=first_line + int(i),
                             column=names[found[j][1]])
    return vertical, [str(k) for k, _ in found]
