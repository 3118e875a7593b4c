"""Segment pitches in the sagittal plane and the angles of a subject file.

All pitches are counter-clockwise rotations seen with forward x to the right and z up
(Ames 2011 Fig. 1). A leg segment's pitch is measured from the downward vertical:
phi = atan2(dx, -dz) with d = lower end - upper end, positive when the lower end lies
ahead of the upper end. A foot's pitch is the heel->toe line above the forward
horizontal (toe up positive), the pelvis pitch the PSIS->ASIS line (midpoints).

With sc/st the stance shank/thigh and nt/nc the swing thigh/shank (Ames (8)):
theta_sf = phi_sc, theta_sk = phi_st - phi_sc, theta_hip = phi_st - phi_nt,
theta_nsk = phi_nt - phi_nc; knees are positive in flexion.
"""

from __future__ import annotations

import numpy as np

#: Columns of the subject file, in file order.
ANGLE_COLUMNS = ("theta_sf", "theta_sk", "theta_hip", "theta_nsk", "stance_foot_pitch",
                 "swing_foot_pitch", "pelvis_pitch")


def leg_pitch(upper: np.ndarray, lower: np.ndarray) -> np.ndarray:
    """Pitch of a leg segment from the downward vertical.

    Args:
        upper: Upper end (hip for the thigh, knee for the shank), shape (N, 2), [m], (x, z).
        lower: Lower end, shape (N, 2), [m].

    Returns:
        Shape (N,), [rad], positive when ``lower`` is ahead of ``upper``.
    """
    d = lower - upper
    return np.arctan2(d[:, 0], -d[:, 1])


def forward_pitch(back: np.ndarray, front: np.ndarray) -> np.ndarray:
    """Pitch of the line back->front above the forward horizontal.

    Args:
        back, front: Points, shape (N, 2), [m], (x, z).

    Returns:
        Shape (N,), [rad], positive when ``front`` is higher than ``back``.
    """
    d = front - back
    return np.arctan2(d[:, 1], d[:, 0])


def segment_pitches(points: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Thigh, shank and foot pitch of both legs and the pelvis pitch.

    Args:
        points: Sagittal body points (see :func:`hzd_cli.human.body_points.body_points`),
            each shape (N, 2), [m].

    Returns:
        ``"R.thigh"``, ``"R.shank"``, ``"R.foot"``, the same for ``"L."``, and
        ``"pelvis"``: shape (N,), [rad].
    """
    pitches = {"pelvis": forward_pitch(points["psis"], points["asis"])}
    for side in ("R", "L"):
        p = {k: points[f"{side}.{k}"] for k in ("hip", "knee", "ankle", "heel", "toe")}
        pitches[f"{side}.thigh"] = leg_pitch(p["hip"], p["knee"])
        pitches[f"{side}.shank"] = leg_pitch(p["knee"], p["ankle"])
        pitches[f"{side}.foot"] = forward_pitch(p["heel"], p["toe"])
    return pitches


def stance_angles(pitches: dict[str, np.ndarray], stance: str) -> dict[str, np.ndarray]:
    """The subject-file angles with leg ``stance`` ("R" or "L") as the stance leg.

    Args:
        pitches: Output of :func:`segment_pitches`, each shape (N,), [rad].
        stance: Side of the stance leg; the other is the swing leg.

    Returns:
        Column name (:data:`ANGLE_COLUMNS`) -> shape (N,), [rad].
    """
    swing = "L" if stance == "R" else "R"
    sc, st = pitches[f"{stance}.shank"], pitches[f"{stance}.thigh"]
    nc, nt = pitches[f"{swing}.shank"], pitches[f"{swing}.thigh"]
    return {
        "theta_sf": sc,
        "theta_sk": st - sc,
        "theta_hip": st - nt,
        "theta_nsk": nt - nc,
        "stance_foot_pitch": pitches[f"{stance}.foot"],
        "swing_foot_pitch": pitches[f"{swing}.foot"],
        "pelvis_pitch": pitches["pelvis"],
    }
