"""Joint angles from OpenSim inverse kinematics -> a virtual sagittal marker trial.

OpenSim's gait models (gait2354, gait2392, Rajagopal 2016) name their coordinates
``pelvis_tilt``, ``pelvis_tx``, ``pelvis_ty``, ``hip_flexion_r``/``_l``,
``knee_angle_r``/``_l`` and ``ankle_angle_r``/``_l``. Their ground frame has x forward,
y up and z to the right, so seen from the right (x to the right, y up) a positive
rotation about z is counter-clockwise, the sense of this package's pitches. Hence, in
the sagittal plane (docs/prepare_data.md):

* pelvis pitch = ``pelvis_tilt`` (OpenSim's posterior tilt is positive, as ours);
* thigh pitch phi_t = ``pelvis_tilt`` + ``hip_flexion`` (flexion moves the knee forward);
* shank pitch phi_s = phi_t + ``knee_angle`` (OpenSim's knee angle is negative in
  flexion, so theta_sk = phi_t - phi_s = -``knee_angle``);
* foot pitch phi_f = phi_s + ``ankle_angle`` (dorsiflexion positive, toe up), zero when
  the shank is vertical and the ankle at OpenSim's neutral.

The stage then needs points, not angles, for heel strikes and events, so the angles are
turned into virtual markers by planar forward kinematics with the segment lengths L_t,
L_c: hip at (``pelvis_tx``, ``pelvis_ty``), knee = hip + L_t (sin phi_t, -cos phi_t),
ankle = knee + L_c (sin phi_s, -cos phi_s); heel and toe from foot proportions of
Winter (4th ed., Fig. 4.1: ankle height 0.039 H, foot length 0.152 H, H from L_t and
L_c as :func:`~hzd_cli.human.anthropometry.estimated_height`), the heel a quarter of
the foot length behind the ankle. The hip's offset from the pelvis origin is left out.
These approximations move the virtual heel and toe, so they affect the event times only:
the angles of the subject file are the IK angles themselves.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.anthropometry import estimated_height
from hzd_cli.human.marker_map import MarkerMap, parse_marker_map
from hzd_cli.human.time_grid import uniform_time
from hzd_cli.human.trials import MarkerTrial, OpenSimTable

ROTATIONS = ("pelvis_tilt", "hip_flexion_r", "hip_flexion_l", "knee_angle_r", "knee_angle_l",
             "ankle_angle_r", "ankle_angle_l")
TRANSLATIONS = ("pelvis_tx", "pelvis_ty")
ANKLE_HEIGHT, FOOT_LENGTH, HEEL_BACK = 0.039, 0.152, 0.25
#: Half width of the virtual pelvis and the lateral offset of the legs, in [m].
HALF_WIDTH = 0.1
VIRTUAL_MAP = parse_marker_map({
    "description": "virtual markers of OpenSim IK coordinates by planar forward kinematics (docs/prepare_data.md)",
    "pelvis": {"right_asis": "R.ASIS", "left_asis": "L.ASIS", "right_psis": "R.PSIS", "left_psis": "L.PSIS"},
    "hip_centre": {"right": "R.hip", "left": "L.hip"},
    "right": {"knee": "R.knee", "ankle": "R.ankle", "heel": "R.heel", "toe": "R.toe"},
    "left": {"knee": "L.knee", "ankle": "L.ankle", "heel": "L.heel", "toe": "L.toe"},
}, name="opensim-ik", source="hzd_cli.human.opensim_angles")


def virtual_marker_trial(table: OpenSimTable, thigh: float, calf: float) -> tuple[MarkerTrial, MarkerMap]:
    """Virtual markers of an IK table (see module docstring) and the map that reads them.

    Args:
        table: The IK ``.mot``/``.sto`` table.
        thigh, calf: Segment lengths L_t and L_c in [m].

    Raises:
        InputDataError: a coordinate is missing, or the file does not say its angle unit.
    """
    if table.in_degrees is None:
        raise InputDataError("the header does not say whether angles are in degrees", file=table.path, row=1,
                             hint="add the header line 'inDegrees=yes' (or 'no') before 'endheader'")
    scale = np.pi / 180 if table.in_degrees else 1.0
    q = {name: table.column(name) * scale for name in ROTATIONS}
    q.update({name: table.column(name) for name in TRANSLATIONS})
    t = table.column("time")
    time, rate = uniform_time(table.path, t, table.first_line, "time")
    markers = _pelvis(q)
    for side, suffix, lateral in (("R", "r", HALF_WIDTH), ("L", "l", -HALF_WIDTH)):
        markers.update(_leg(q, side, suffix, lateral, thigh, calf))
    return MarkerTrial(table.path, time, rate, markers, table.first_line, start=float(t[0])), VIRTUAL_MAP


def _point(x: np.ndarray, y: np.ndarray, z: float) -> np.ndarray:
    """Lab positions (N, 3) from sagittal x (forward), y (up) and a lateral offset z, [m]."""
    return np.column_stack([x, y, np.full_like(x, z)])


def _pelvis(q: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    tilt, x, y = q["pelvis_tilt"], q["pelvis_tx"], q["pelvis_ty"]
    dx, dy = HALF_WIDTH * np.cos(tilt), HALF_WIDTH * np.sin(tilt)
    return {"R.ASIS": _point(x + dx, y + dy, HALF_WIDTH), "L.ASIS": _point(x + dx, y + dy, -HALF_WIDTH),
            "R.PSIS": _point(x - dx, y - dy, HALF_WIDTH), "L.PSIS": _point(x - dx, y - dy, -HALF_WIDTH)}


def _leg(q: dict[str, np.ndarray], side: str, suffix: str, lateral: float, thigh: float,
         calf: float) -> dict[str, np.ndarray]:
    """Virtual hip, knee, ankle, heel and toe of one leg."""
    thigh_pitch = q["pelvis_tilt"] + q[f"hip_flexion_{suffix}"]
    shank_pitch = thigh_pitch + q[f"knee_angle_{suffix}"]
    foot_pitch = shank_pitch + q[f"ankle_angle_{suffix}"]
    hip = np.column_stack([q["pelvis_tx"], q["pelvis_ty"]])
    knee = hip + thigh * np.column_stack([np.sin(thigh_pitch), -np.cos(thigh_pitch)])
    ankle = knee + calf * np.column_stack([np.sin(shank_pitch), -np.cos(shank_pitch)])
    height = estimated_height(thigh, calf)
    along = np.column_stack([np.cos(foot_pitch), np.sin(foot_pitch)])
    down = np.column_stack([np.sin(foot_pitch), -np.cos(foot_pitch)])
    heel = ankle - HEEL_BACK * FOOT_LENGTH * height * along + ANKLE_HEIGHT * height * down
    toe = heel + FOOT_LENGTH * height * along
    points = {"hip": hip, "knee": knee, "ankle": ankle, "heel": heel, "toe": toe}
    return {f"{side}.{name}": _point(p[:, 0], p[:, 1], lateral) for name, p in points.items()}
