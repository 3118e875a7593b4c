"""A synthetic subject with known walking-function parameters."""

from __future__ import annotations

import numpy as np

from hzd_cli.human.subject import Subject
from hzd_cli.model.outputs.walking_functions import CWF

#: Known parameters (Jiang Table II magnitudes; theta_hip in Ames's sign).
KNOWN = {
    "v": 0.95,
    "theta_hip": np.array([0.9805, 6.0632, 0.9366, 2.6750, -0.3527]),
    "theta_sk": np.array([-0.1739, 13.6644, 0.0397, 3.3222, 0.3332]),
    "theta_nsk": np.array([-0.3439, 10.5728, 0.0464, -0.8606, 0.6812]),
}
THIGH, SHANK = 0.43, 0.41


def synthetic_subject(noise: float = 0.0, seed: int = 0, samples: int = 101, duration: float = 0.55) -> Subject:
    """A step whose linear outputs are exact CWFs and whose p_hip_lin is exactly v t."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, duration, samples)
    cwf = CWF()
    sk = cwf.value(t, KNOWN["theta_sk"])
    hip = cwf.value(t, KNOWN["theta_hip"])
    nsk = cwf.value(t, KNOWN["theta_nsk"])
    offset = -(SHANK + THIGH) * 0.35 - THIGH * sk[0]   # so that theta_sf(0) = 0.35 rad
    sf = -(KNOWN["v"] * t + offset + THIGH * sk) / (SHANK + THIGH)
    angles = {"theta_sf": sf, "theta_sk": sk, "theta_hip": hip, "theta_nsk": nsk}
    angles = {k: v + noise * rng.standard_normal(v.size) for k, v in angles.items()}
    meta = {"subject": "synthetic", "source": "synthetic (tests/support/synthetic.py)", "licence": "CC0",
            "walking_speed_m_s": KNOWN["v"], "thigh_length_m": THIGH, "calf_length_m": SHANK,
            "height_m": 1.7, "height_source": "nominal", "mass_kg": 70.0, "mass_source": "nominal"}
    return Subject(None, meta, t, angles, {k: np.full(samples, 0.01) for k in angles})
