"""Subject files ``data/subjectN.csv``: one averaged human step plus anthropometrics.

Format (documented in docs/formats.md):

* A metadata block of lines starting with ``# ``; stripped of that prefix they form a
  YAML mapping (``subject``, ``source``, ``licence``, ``walking_speed_m_s``,
  ``thigh_length_m``, ``calf_length_m``, ``height_m``, ``height_source``, ``mass_kg``,
  ``mass_source``, ``steps_averaged``, ``step_duration_s``, ...).
* Then a CSV header and one row per sample. ``t`` is the time from heel strike in [s];
  every angle is in [rad] with the sign conventions of Ames 2011 Fig. 1 and (8):
  each segment's pitch is its counter-clockwise rotation in the sagittal plane (x
  forward, z up), from the downward vertical for leg segments (positive when the lower
  end lies ahead of the upper end) and from the forward horizontal for feet (positive
  toe up) and for the pelvis (PSIS->ASIS line).

Columns: ``t``, ``theta_sf`` (stance shank pitch), ``theta_sk`` (stance thigh - stance
shank), ``theta_hip`` (stance thigh - swing thigh), ``theta_nsk`` (swing thigh - swing
shank), optionally ``stance_foot_pitch``, ``swing_foot_pitch``, ``pelvis_pitch``; each
angle may have a ``<name>_sd`` column with its standard deviation over the steps.
"""

from __future__ import annotations

import csv
import difflib
import io
import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InputDataError
from hzd_cli.human.subject import Subject
from hzd_cli.io.artifact import write_text_atomic
from hzd_cli.io.strict_yaml import read_text

REQUIRED_COLUMNS = ("t", "theta_sf", "theta_sk", "theta_hip", "theta_nsk")
OPTIONAL_COLUMNS = ("stance_foot_pitch", "swing_foot_pitch", "pelvis_pitch")
REQUIRED_METADATA = ("subject", "source", "licence", "thigh_length_m", "calf_length_m", "mass_kg",
                     "mass_source", "height_m", "height_source", "walking_speed_m_s")
#: Largest plausible magnitude of a sagittal joint or segment angle in radians (~170 deg).
MAX_ANGLE_RAD = 3.0


def write_subject_csv(path: Path | str, subject: Subject) -> None:
    """Write a subject file (atomically: temporary file, then rename)."""
    target = Path(path)
    missing = [k for k in REQUIRED_METADATA if k not in subject.metadata]
    if missing:
        raise ValueError(f"subject metadata lacks {missing}")
    columns = ["t"] + [c for c in REQUIRED_COLUMNS[1:] + OPTIONAL_COLUMNS if c in subject.angles]
    sd_columns = [f"{c}_sd" for c in columns[1:] if c in subject.sd]
    meta = yaml.safe_dump(subject.metadata, sort_keys=False, allow_unicode=True, width=10_000)
    buf = io.StringIO()
    for line in meta.splitlines():
        buf.write(f"# {line}\n")
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns + sd_columns)
    for k in range(len(subject.t)):
        row = [subject.t[k]] + [subject.angles[c][k] for c in columns[1:]]
        row += [subject.sd[c[:-3]][k] for c in sd_columns]
        writer.writerow([f"{v:.7g}" for v in row])
    write_text_atomic(target, buf.getvalue())


def read_subject_csv(path: Path | str) -> Subject:
    """Read and validate a subject file.

    Raises:
        InputDataError: empty file, bad metadata, missing or misnamed columns, values
            that are not finite numbers, time not strictly increasing, or angles that
            are evidently in degrees. The message names the file, line and column.
    """
    p = Path(path)
    if not p.is_file():
        raise InputDataError("no such file", file=p)
    try:
        text = read_text(p, "subject file")
    except ConfigError as error:
        raise InputDataError(error.message.removeprefix(f"{p}: "), file=p) from None
    if not text.strip():
        raise InputDataError("the file is empty", file=p,
                             hint="write it with 'hzd prepare-data' (format in docs/formats.md)")
    lines = text.splitlines()
    n_meta = 0
    while n_meta < len(lines) and lines[n_meta].startswith("#"):
        n_meta += 1
    metadata = _parse_metadata(p, lines[:n_meta])
    table = lines[n_meta:]
    if not table:
        raise InputDataError("no header row after the metadata block", file=p, row=n_meta + 1)
    header = [h.strip() for h in next(csv.reader([table[0]]))]
    header_row = n_meta + 1
    _check_header(p, header, header_row)
    rows = [r for r in csv.reader(table[1:])]
    data = np.empty((len(rows), len(header)))
    for i, row in enumerate(rows):
        line_no = header_row + 1 + i
        if len(row) != len(header):
            raise InputDataError(f"has {len(row)} fields, the header has {len(header)}", file=p, row=line_no)
        for j, cell in enumerate(row):
            try:
                value = float(cell)
            except ValueError:
                raise InputDataError(f"{cell!r} is not a number", file=p, row=line_no,
                                     column=header[j]) from None
            if not math.isfinite(value):
                raise InputDataError(f"value {cell!r} is not finite", file=p, row=line_no, column=header[j],
                                     hint="fill or cut the gap in the raw data before writing the subject file")
            data[i, j] = value
    if len(rows) < 2:
        raise InputDataError(f"has {len(rows)} data rows; a step needs many samples", file=p)
    cols = {h: data[:, j] for j, h in enumerate(header)}
    _check_time(p, cols["t"], header_row)
    for name in header[1:]:
        _check_angle(p, name, cols[name], header_row)
    angles = {h: v for h, v in cols.items() if h != "t" and not h.endswith("_sd")}
    sd = {h[:-3]: v for h, v in cols.items() if h.endswith("_sd")}
    return Subject(path=p, metadata=metadata, t=cols["t"], angles=angles, sd=sd)


def _parse_metadata(p: Path, lines: list[str]) -> dict[str, Any]:
    body = "\n".join(line[2:] if line.startswith("# ") else line[1:] for line in lines)
    try:
        meta = yaml.safe_load(body) if body.strip() else {}
    except yaml.YAMLError as error:
        raise InputDataError(f"the metadata block is not valid YAML ({error})", file=p) from error
    if not isinstance(meta, dict):
        raise InputDataError("the metadata block must be '# key: value' lines", file=p, row=1)
    for key in REQUIRED_METADATA:
        if key not in meta:
            raise InputDataError(f"metadata key '{key}' is missing", file=p, row=1,
                                 hint="see docs/formats.md for the keys of a subject file")
    for key in ("thigh_length_m", "calf_length_m", "mass_kg", "height_m", "walking_speed_m_s"):
        value = meta[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
            raise InputDataError(f"metadata '{key}' must be a positive number, got {value!r}", file=p, row=1)
    for key in ("thigh_length_m", "calf_length_m"):
        if not 0.1 < meta[key] < 1.5:
            raise InputDataError(f"metadata '{key}' = {meta[key]} is not a plausible length in metres",
                                 file=p, row=1, hint="lengths are in metres, e.g. 0.42")
    return meta


def _check_header(p: Path, header: list[str], row: int) -> None:
    known = set(REQUIRED_COLUMNS + OPTIONAL_COLUMNS)
    known |= {f"{c}_sd" for c in known if c != "t"}
    for name in header:
        if name not in known:
            close = difflib.get_close_matches(name, sorted(known), n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"known columns: {', '.join(sorted(known))}"
            raise InputDataError("unknown column", file=p, row=row, column=name, hint=hint)
    for name in REQUIRED_COLUMNS:
        if name not in header:
            raise InputDataError(f"required column '{name}' is missing", file=p, row=row,
                                 hint=f"required columns: {', '.join(REQUIRED_COLUMNS)}")
    seen = set()
    for name in header:
        if name in seen:
            raise InputDataError("column appears twice", file=p, row=row, column=name)
        seen.add(name)


def _check_time(p: Path, t: np.ndarray, header_row: int) -> None:
    steps = np.diff(t)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        k = int(bad[0]) + 1
        what = "repeats the previous time" if steps[bad[0]] == 0 else "is earlier than the previous one"
        raise InputDataError(f"time {t[k]:g} s {what}; time must increase strictly", file=p,
                             row=header_row + 1 + k, column="t")
    if abs(t[0]) > 1e-9:
        raise InputDataError(f"time must start at 0 (heel strike), starts at {t[0]:g} s", file=p,
                             row=header_row + 1, column="t")


def _check_angle(p: Path, name: str, values: np.ndarray, header_row: int) -> None:
    k = int(np.argmax(np.abs(values)))
    if abs(values[k]) > MAX_ANGLE_RAD:
        raise InputDataError(f"|{values[k]:g}| is not a plausible angle in radians; the column looks like "
                             "degrees", file=p, row=header_row + 1 + k, column=name,
                             hint="angles must be in radians (multiply degrees by pi/180)")
