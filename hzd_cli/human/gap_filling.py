"""Gaps in marker trajectories: trimming the ends, filling short gaps, refusing long ones.

Lab trials often start and end with frames where some marker is not yet seen, and lose
a marker for a few frames in between. For the markers the stage needs:

1. the trial is cut to the frames from the first to the last in which all of them are
   seen (the trial's ``start`` moves by the frames cut, so that force plates stay
   aligned);
2. a cluster marker is filled from its cluster where possible
   (:func:`hzd_cli.human.clusters.fill_from_cluster`, with ``--static``);
3. every remaining gap of at most ``max_gap`` frames is interpolated by a cubic spline
   through all seen frames of that marker (scipy ``CubicSpline``, per coordinate);
4. a longer gap is an :class:`~hzd_cli.errors.InputDataError` naming the marker and its
   frames: nothing is invented over it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy.interpolate import CubicSpline

from hzd_cli.errors import InputDataError
from hzd_cli.human.trials import MarkerTrial


@dataclass
class GapReport:
    """What was done to a trial's needed markers.

    Attributes:
        trimmed_start, trimmed_end: Frames cut at the start and at the end.
        from_cluster: Marker -> frames filled from its cluster.
        interpolated: Marker -> frames filled by interpolation.
    """

    trimmed_start: int = 0
    trimmed_end: int = 0
    from_cluster: dict[str, int] = field(default_factory=dict)
    interpolated: dict[str, int] = field(default_factory=dict)

    def summary(self) -> dict[str, object]:
        """JSON-ready record (for the subject file)."""
        return {"trimmed_frames": [self.trimmed_start, self.trimmed_end],
                "filled_from_cluster": dict(self.from_cluster), "interpolated": dict(self.interpolated)}


def trim_to_seen(trial: MarkerTrial, names: list[str]) -> tuple[MarkerTrial, int, int]:
    """Cut the frames before the first and after the last in which every marker of
    ``names`` is seen.

    Returns:
        The cut trial (time again from 0, ``start`` advanced), frames cut at the start
        and at the end.

    Raises:
        InputDataError: no frame shows all of them.
    """
    seen = np.all([~np.isnan(trial.markers[n]).any(axis=1) for n in names], axis=0)
    if not seen.any():
        never = [n for n in names if np.isnan(trial.markers[n]).any(axis=1).all()]
        raise InputDataError(f"no frame shows all the markers needed ({', '.join(never) or 'never together'} "
                             "never seen)", file=trial.path, hint="check the marker map against the trial")
    first, last = int(np.argmax(seen)), int(len(seen) - 1 - np.argmax(seen[::-1]))
    if first == 0 and last == trial.frames - 1:
        return trial, 0, 0
    markers = {n: v[first:last + 1].copy() for n, v in trial.markers.items()}
    cut = replace(trial, time=trial.time[:last + 1 - first], markers=markers,
                  first_line=trial.first_line + first if trial.first_line else 0,
                  start=trial.start + first / trial.rate)
    return cut, first, trial.frames - 1 - last


def interpolate_gaps(trial: MarkerTrial, names: list[str], max_gap: int) -> dict[str, int]:
    """Fill the gaps of at most ``max_gap`` frames of each marker in ``names`` (in place).

    Returns:
        Marker -> number of frames filled.

    Raises:
        InputDataError: a gap is longer than ``max_gap`` frames, or touches an end.
    """
    filled = {}
    for name in names:
        xyz = trial.markers[name]
        missing = np.isnan(xyz).any(axis=1)
        if not missing.any():
            continue
        for start, stop in _runs(missing):
            if stop - start > max_gap or start == 0 or stop == trial.frames:
                raise InputDataError(_gap_text(trial, name, start, stop, max_gap), file=trial.path,
                                     row=trial.first_line + start if trial.first_line else None, column=name,
                                     hint="raise --max-gap, cut the trial, or fill the gap in the lab software")
        seen = ~missing
        spline = CubicSpline(trial.time[seen], xyz[seen], axis=0)
        xyz[missing] = spline(trial.time[missing])
        filled[name] = int(missing.sum())
    return filled


def _runs(missing: np.ndarray) -> list[tuple[int, int]]:
    """(first, one past last) frame of each run of True."""
    edges = np.diff(np.concatenate([[0], missing.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


def _gap_text(trial: MarkerTrial, name: str, start: int, stop: int, max_gap: int) -> str:
    t0, t1 = trial.start + start / trial.rate, trial.start + (stop - 1) / trial.rate
    return (f"marker '{name}' is not seen in frames {start}-{stop - 1} (t = {t0:.3f}-{t1:.3f} s), a gap of "
            f"{stop - start} frames; at most {max_gap} are filled")
