"""A subject: one averaged human step (sagittal angles over time) plus anthropometrics.

The angle columns and metadata keys are those of the subject file (docs/formats.md, read and
written by :mod:`hzd_cli.io.subject_csv`); angles in [rad] with the sign conventions of Ames 2011
Fig. 1 and (8).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np


@dataclass
class Subject:
    """One subject's averaged step.

    Attributes:
        path: File it was read from (None if built in memory).
        metadata: The metadata block (see module docstring).
        t: Sample times from heel strike, shape (K,), [s].
        angles: Column name -> mean angle over the steps, shape (K,), [rad].
        sd: Column name -> standard deviation over the steps, shape (K,), [rad].
    """

    path: Path | None
    metadata: dict[str, Any]
    t: np.ndarray
    angles: dict[str, np.ndarray]
    sd: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def name(self) -> str:
        return str(self.metadata["subject"])

    @property
    def thigh_length(self) -> float:
        """Thigh length L_t in [m]."""
        return float(self.metadata["thigh_length_m"])

    @property
    def calf_length(self) -> float:
        """Calf (shank) length L_c in [m]."""
        return float(self.metadata["calf_length_m"])

    @property
    def mass(self) -> float:
        """Body mass in [kg] (see ``mass_source``: measured or nominal)."""
        return float(self.metadata["mass_kg"])

    @property
    def duration(self) -> float:
        """Duration of the step t^H[K] in [s]."""
        return float(self.t[-1])
