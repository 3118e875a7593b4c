"""The human's sagittal kinematics over a step, as outputs see it.

The subject file holds the joint angles of Ames Fig. 1 (theta_sf, theta_sk, theta_hip,
theta_nsk) and foot pitches; segment pitches follow from (8)'s conventions:
stance shank = theta_sf, stance thigh = theta_sf + theta_sk,
swing thigh = stance thigh - theta_hip, swing shank = swing thigh - theta_nsk.
Points are placed by the planar leg chain of the subject's segment lengths with the
stance ankle at the origin, the point-foot model of Ames Fig. 1 (b).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.human.subject import Subject


class HumanKinematics:
    """Kinematics of one averaged human step (arrays of shape (K,)).

    Args:
        angles: Column name -> samples [rad] (the columns of a subject file).
        thigh: Thigh length L_t [m].
        shank: Calf length L_c [m].
    """

    def __init__(self, angles: dict[str, np.ndarray], thigh: float, shank: float) -> None:
        sc = np.asarray(angles["theta_sf"], dtype=float)
        st = sc + angles["theta_sk"]
        nt = st - angles["theta_hip"]
        nc = nt - angles["theta_nsk"]
        self._pitch = {"stance_shank": sc, "stance_thigh": st, "swing_thigh": nt, "swing_shank": nc}
        for foot in ("stance_foot", "swing_foot"):
            if f"{foot}_pitch" in angles:
                self._pitch[foot] = np.asarray(angles[f"{foot}_pitch"], dtype=float)
        # no trunk markers in the shipped data: the trunk's reference is upright (Zhao Ex. 9's theta_tor = 0)
        self._pitch["torso"] = np.zeros_like(sc)
        self._length = {"thigh": float(thigh), "shank": float(shank)}
        zero = np.zeros_like(sc)
        knee = (-shank * np.sin(sc), shank * np.cos(sc))
        hip = (knee[0] - thigh * np.sin(st), knee[1] + thigh * np.cos(st))
        swing_knee = (hip[0] + thigh * np.sin(nt), hip[1] - thigh * np.cos(nt))
        swing_ankle = (swing_knee[0] + shank * np.sin(nc), swing_knee[1] - shank * np.cos(nc))
        self._point = {"stance_ankle": (zero, zero), "stance_knee": knee, "hip": hip,
                       "swing_knee": swing_knee, "swing_ankle": swing_ankle}

    @classmethod
    def of_subject(cls, subject: Subject) -> "HumanKinematics":
        """Kinematics of a subject file's mean step."""
        return cls(subject.angles, subject.thigh_length, subject.calf_length)

    def pitch(self, segment: str) -> np.ndarray:
        try:
            return self._pitch[segment]
        except KeyError:
            raise KeyError(f"the human data has no pitch of '{segment}'") from None

    def point(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        return self._point[name]

    def length(self, segment: str) -> float:
        return self._length[segment]
