"""Treadmill trials: walking direction and speed when the pelvis stays in place.

On a treadmill the pelvis travels less than a step, so the overground rule (direction of
the pelvis's travel, :mod:`hzd_cli.human.sagittal`) does not apply. Instead the walking
direction is the principal direction of the heels' horizontal motion relative to the
pelvis centre (they swing fore and aft along it), signed so that the ASIS midpoint lies
ahead of the posterior pelvis point. A trial is a treadmill trial when each heel's
excursion relative to the pelvis along that direction exceeds :data:`MIN_HEEL_EXCURSION_M`
(a standing trial's heels do not move).

The walking speed of a step is the pelvis's own speed plus the belt speed, the backward
speed of the stance ankle while its foot is flat on the belt: the slope of a straight
line fitted to the stance ankle's forward position from 20 % to 45 % of the step
(foot flat is at 16-21 % and heel lift at 49-77 % of the shipped subjects' steps).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.human.sagittal import HORIZONTAL

#: Smallest fore-aft range of each heel relative to the pelvis for a treadmill trial, in [m].
MIN_HEEL_EXCURSION_M = 0.3
#: Part of a step (fractions of its duration) in which the stance foot is flat.
FLAT_WINDOW = (0.20, 0.45)


def treadmill_direction(points: dict[str, np.ndarray]) -> np.ndarray | None:
    """Walking direction of a treadmill trial, or None if the heels do not swing.

    Args:
        points: Body points ``"R.heel"``, ``"L.heel"``, ``"pelvis"``, ``"asis"``, ``"psis"``,
            each shape (N, 3), [m], lab frame (Y vertical).

    Returns:
        Unit horizontal vector, shape (3,), or None.
    """
    relative = np.concatenate([points[f"{s}.heel"] - points["pelvis"] for s in ("R", "L")])[:, HORIZONTAL]
    principal = np.linalg.svd(relative - relative.mean(axis=0), full_matrices=False)[2][0]
    for side in ("R", "L"):
        along = (points[f"{side}.heel"] - points["pelvis"])[:, HORIZONTAL] @ principal
        if np.ptp(along) < MIN_HEEL_EXCURSION_M:
            return None
    if np.mean((points["asis"] - points["psis"])[:, HORIZONTAL] @ principal) < 0:
        principal = -principal
    direction = np.zeros(3)
    direction[list(HORIZONTAL)] = principal
    return direction


def belt_speed(time: np.ndarray, stance_ankle_x: np.ndarray, start: float, end: float) -> float:
    """Belt speed during one step, from the stance ankle while its foot is flat.

    Args:
        time: Frame times, shape (N,), [s].
        stance_ankle_x: Forward position of the stance ankle, shape (N,), [m], filtered.
        start, end: The step's heel strikes in [s].

    Returns:
        Speed in [m/s], positive when the belt carries the foot backward.
    """
    lo, hi = (start + f * (end - start) for f in FLAT_WINDOW)
    inside = (time >= lo) & (time <= hi)
    if inside.sum() < 2:
        inside = np.argsort(np.abs(time - 0.5 * (lo + hi)))[:2]
    slope = np.polyfit(time[inside], stance_ankle_x[inside], 1)[0]
    return float(-slope)
