"""Hip-joint centres from the pelvis markers by published regressions.

Both regressions are written in the pelvis frame of their papers: origin at the ASIS
midpoint, z from the left to the right ASIS, x anterior (the ASIS midpoint minus the
posterior point, PSIS midpoint or sacral marker, made perpendicular to z), y = z x x
superior. PW is the inter-ASIS distance and PD the pelvis depth, the distance from the
ASIS midpoint to the posterior point, both in [mm] in the formulas:

* Harrington et al. 2007, "Prediction of the hip joint centre in adults, children, and
  patients with cerebral palsy based on magnetic resonance imaging", J Biomech
  40(3):595-602, doi:10.1016/j.jbiomech.2006.02.003, the equations from pelvis width and
  depth only: x = -0.24 PD - 9.9, y = -0.30 PW - 10.9, z = +-(0.33 PW + 7.3) [mm];
* Bell, Pedersen and Brand 1990, "A comparison of the accuracy of several hip center
  location prediction methods", J Biomech 23(6):617-621: x = -0.19 PW, y = -0.30 PW,
  z = +-0.36 PW.

The sign of z is + for the right hip. The sacral marker lies a little posterior of the
PSIS midpoint, which lengthens PD by about its offset; Harrington's x moves by 0.24 of it.
"""

from __future__ import annotations

import numpy as np

#: Harrington 2007: (coefficient of PD, coefficient of PW, constant [mm]) per axis.
HARRINGTON = {"x": (-0.24, 0.0, -9.9), "y": (0.0, -0.30, -10.9), "z": (0.0, 0.33, 7.3)}
#: Bell 1990: the same layout (no PD term, no constant).
BELL = {"x": (0.0, -0.19, 0.0), "y": (0.0, -0.30, 0.0), "z": (0.0, 0.36, 0.0)}
RULES = {"harrington": HARRINGTON, "bell": BELL}


def pelvis_frame(right_asis: np.ndarray, left_asis: np.ndarray,
                 posterior: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The regressions' pelvis frame per frame.

    Args:
        right_asis, left_asis: ASIS markers, shape (N, 3), [m], lab frame.
        posterior: PSIS midpoint or sacral marker, shape (N, 3), [m].

    Returns:
        Origin (ASIS midpoint), shape (N, 3), [m], and rotation matrices whose columns
        are the x (anterior), y (superior), z (right) axes in the lab frame, shape (N, 3, 3).
    """
    origin = 0.5 * (right_asis + left_asis)
    z = _unit(right_asis - left_asis)
    forward = origin - posterior
    x = _unit(forward - np.sum(forward * z, axis=1, keepdims=True) * z)
    y = np.cross(z, x)
    return origin, np.stack([x, y, z], axis=2)


def hip_centres(rule: str, right_asis: np.ndarray, left_asis: np.ndarray,
                posterior: np.ndarray) -> dict[str, np.ndarray]:
    """Right and left hip centres by ``rule`` (``"harrington"`` or ``"bell"``).

    Args:
        rule: Key of :data:`RULES`.
        right_asis, left_asis, posterior: As :func:`pelvis_frame`, [m].

    Returns:
        ``{"R": (N, 3), "L": (N, 3)}`` in [m], lab frame.
    """
    origin, axes = pelvis_frame(right_asis, left_asis, posterior)
    width_mm = 1e3 * np.linalg.norm(right_asis - left_asis, axis=1)
    depth_mm = 1e3 * np.linalg.norm(origin - posterior, axis=1)
    coefficients = RULES[rule]
    local = {axis: c_pd * depth_mm + c_pw * width_mm + const for axis, (c_pd, c_pw, const) in coefficients.items()}
    out = {}
    for side, sign in (("R", 1.0), ("L", -1.0)):
        offset_m = 1e-3 * np.column_stack([local["x"], local["y"], sign * local["z"]])
        out[side] = origin + np.einsum("nij,nj->ni", axes, offset_m)
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=1, keepdims=True)
