"""The uniform time grid of a sampled trial, checked against the file's time column.

A reader passes the column it read; the grid is ``arange(N) / rate`` from 0, with the
rate declared by the file or the one that reproduces the column to the millisecond the
files print. Every problem is an :class:`~hzd_cli.errors.InputDataError` naming the
file, the line and the column.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError

#: Largest difference between a file's Time column and the uniform grid it implies, in
#: [s]: the files print times to the millisecond.
TIME_TOLERANCE_S = 0.0005 + 1e-6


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
