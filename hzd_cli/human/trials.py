"""The trials the lab readers return (:mod:`hzd_cli.io.lab`) and the computations of this package take.

Units are SI: times in [s], positions in [m] in the lab frame with Y vertical (the
readers rotate other frames, :mod:`hzd_cli.human.lab_axes`), forces in [N].
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError


@dataclass
class MarkerTrial:
    """One motion-capture trial.

    Attributes:
        path: The file it was read from.
        time: Frame times from 0, shape (N,), [s], uniform at ``rate``.
        rate: Sampling rate in [Hz].
        markers: Marker name -> positions, shape (N, 3), [m], lab frame, NaN in gaps.
        first_line: 1-based line of frame 0 in the file (line of frame i = first_line + i).
        origin: Original file path named in a TRC header ('' for other formats).
        start: Time of frame 0 on the file's own clock in [s] (0 unless the file's time
            starts later or the trial was cut), to align force files.
    """

    path: Path
    time: np.ndarray
    rate: float
    markers: dict[str, np.ndarray]
    first_line: int
    origin: str = ""
    start: float = 0.0

    @property
    def frames(self) -> int:
        """Number of frames N."""
        return len(self.time)

    @property
    def duration(self) -> float:
        """Time of the last frame in [s]."""
        return float(self.time[-1])



@dataclass
class ForceTrial:
    """Vertical ground reaction forces of one trial.

    Attributes:
        path: The file it was read from.
        time: Sample times from 0, shape (M,), [s].
        rate: Sampling rate in [Hz].
        vertical: Vertical force of each plate, shape (M, P), [N] (upward positive).
        plates: Plate labels, length P (``"1"``, ``"2"``, ...).
        start: Time of sample 0 on the file's own clock in [s] (see ``MarkerTrial.start``).
    """

    path: Path
    time: np.ndarray
    rate: float
    vertical: np.ndarray
    plates: list[str]
    start: float = 0.0



@dataclass
class OpenSimTable:
    """One ``.mot``/``.sto`` table.

    Attributes:
        path: The file.
        columns: Column name -> values, shape (R,), in the file's units.
        in_degrees: True/False from the header, None if it does not say.
        first_line: 1-based line of the first data row.
    """

    path: Path
    columns: dict[str, np.ndarray]
    in_degrees: bool | None
    first_line: int

    def column(self, name: str) -> np.ndarray:
        """One column, or an InputDataError naming it."""
        if name not in self.columns:
            raise InputDataError(f"column '{name}' is missing", file=self.path, row=self.first_line - 1,
                                 column=name, hint=f"the file has: {', '.join(list(self.columns)[:12])} ...")
        return self.columns[name]
