"""The papers' published numbers that the reproductions put beside ours.

Ames 2011: Table 1 (CWF fits), Table 2 (PHZD fits), Sect. 6 (max joint speed, times);
Jiang et al.: Table II (fits of the mean subject), Table III (six output combinations);
Zhao et al.: the Poincare eigenvalues of Ex. 13 (AMBER2) and Ex. 14 (ATRIAS).
Jiang's theta_hip is measured the other way round (their theta_hip = -ours): its CWF
parameters a1, a3, a5 are negated by :func:`jiang_to_ames_hip` before comparison.
"""

from __future__ import annotations

import numpy as np

#: Ames 2011 Table 1: subject -> output -> (params, correlation); cost per subject.
AMES_TABLE1 = {
    1: {"p_hip": ([1.1969], 0.9995), "m_nsl": ([0.2021, 7.8404, 0.2248, -0.8070, 0.1871], 0.9998),
        "theta_sk": ([-0.0828, 13.316, 0.2073, 4.1551, 0.2574], 0.9933),
        "theta_nsk": ([-0.3809, -10.979, -0.1966, -0.4215, 0.6585], 0.9990)},
    2: {"p_hip": ([1.0104], 0.9992), "m_nsl": ([0.2040, 7.3406, 0.2417, -0.6368, 0.2147], 0.9999),
        "theta_sk": ([-0.0800, 13.379, 0.0865, 1.6614, 0.2198], 0.9807),
        "theta_nsk": ([-0.3914, -10.516, -0.1562, -0.5243, 0.6789], 0.9995)},
    3: {"p_hip": ([1.2372], 0.9990), "m_nsl": ([0.2618, 7.2804, 0.2615, -0.6769, 0.1490], 1.0000),
        "theta_sk": ([-0.1939, 16.152, 0.0745, 4.9945, 0.3801], 0.9561),
        "theta_nsk": ([-0.3190, 10.903, 0.1539, -1.0190, 0.7790], 0.9995)},
}
AMES_TABLE1_COST = {1: 0.017, 2: 0.029, 3: 0.057}

#: Ames 2011 Table 2 (PHZD-constrained fits).
AMES_TABLE2 = {
    1: {"p_hip": ([1.1534], 0.9995), "m_nsl": ([0.1407, 7.7813, 0.1332, -2.2899, 0.2359], 0.9940),
        "theta_sk": ([-0.1942, 9.1241, 0.8089, 11.490, 0.2290], 0.9185),
        "theta_nsk": ([-0.3248, 9.2836, 0.4103, -0.2790, 0.5517], 0.9960)},
    2: {"p_hip": ([0.9812], 0.9992), "m_nsl": ([0.0731, 8.1450, 0.1355, -2.6624, 0.2774], 0.9850),
        "theta_sk": ([-0.1677, 11.852, 0.2684, 6.3379, 0.2010], 0.9074),
        "theta_nsk": ([-0.3667, -8.8272, -0.4053, -0.1707, 0.5662], 0.9959)},
    3: {"p_hip": ([1.2287], 0.9990), "m_nsl": ([0.0876, 7.9627, 0.0552, -4.2023, 0.3517], 0.9944),
        "theta_sk": ([-0.3283, 10.279, 0.5051, 11.273, 0.3638], 0.8877),
        "theta_nsk": ([-0.2432, 8.6235, 0.4105, -0.9881, 0.6053], 0.9947)},
}
AMES_TABLE2_COST = {1: 0.2152, 2: 0.3055, 3: 0.2949}
AMES_SPEED = {"phzd_max_joint_speed": 6.0, "non_hzd_max_joint_speed": 12.0,
              "full_optimization_seconds": 10.0, "under_optimization_seconds": 12 * 60.0}

#: Jiang et al. Table II (mean subject): output -> (params, correlation), Jiang's hip sign.
JIANG_TABLE2 = {
    "p_hip": ([1.1065], 0.9990), "p_hip_lin": ([0.9337], 0.9991),
    "m_nsl": ([0.1662, 7.2502, 0.2539, -0.8875, 0.1742], 0.9999),
    "m_nsl_lin": ([0.0117, 8.6591, 0.1153, -2.1554, 0.2419], 0.9997),
    "theta_hip": ([-0.9805, 6.0632, -0.9366, 2.6750, 0.3527], 0.9997),
    "theta_sk": ([-0.1739, 13.6644, 0.0397, 3.3222, 0.3332], 0.9934),
    "theta_nsk": ([-0.3439, 10.5728, 0.0464, -0.8606, 0.6812], 0.9996),
}

#: Jiang et al. Table III: combination -> (cost, {output: correlation}).
JIANG_TABLE3 = {
    "Y1": (1.98, {"p_hip": 0.9990, "m_nsl": 0.9951, "theta_sk": 0.9517, "theta_nsk": 0.9884}),
    "Y2": (3.05, {"p_hip": 0.9990, "m_nsl_lin": 0.9917, "theta_sk": 0.9551, "theta_nsk": 0.9978}),
    "Y3": (2.08, {"p_hip": 0.9990, "theta_hip": 0.9974, "theta_sk": 0.9522, "theta_nsk": 0.9867}),
    "Y4": (1.87, {"p_hip_lin": 0.9991, "m_nsl": 0.9956, "theta_sk": 0.9537, "theta_nsk": 0.9978}),
    "Y5": (2.27, {"p_hip_lin": 0.9991, "m_nsl_lin": 0.9963, "theta_sk": 0.9809, "theta_nsk": 0.9991}),
    "Y6": (1.53, {"p_hip_lin": 0.9991, "theta_hip": 0.9972, "theta_sk": 0.9788, "theta_nsk": 0.9977}),
}

#: Zhao et al. 2016, Ex. 13: largest Poincare eigenvalue magnitude of AMBER2's gait ("0.3422e-8").
ZHAO_AMBER2_MAX_EIGENVALUE = 0.3422e-8
#: Zhao et al. 2016, Ex. 14: largest Poincare eigenvalue magnitude of ATRIAS's gait at eps = 100.
ZHAO_ATRIAS_MAX_EIGENVALUE = 0.7135


def jiang_to_ames_hip(params: list[float]) -> list[float]:
    """A CWF of Jiang's theta_hip as one of Ames's: y -> -y negates a1, a3 and a5."""
    a = np.asarray(params, dtype=float).copy()
    a[[0, 2, 4]] *= -1.0
    return a.tolist()
