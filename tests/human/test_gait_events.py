"""Gait events from markers against the force plates: heel strikes and toe-offs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hzd_cli.human import gait_events, plate_events
from hzd_cli.human.sagittal import to_sagittal
from hzd_cli.human.trial_analysis import analyse_trial
from hzd_cli.io.lab.force_files import read_force_trial
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.marker_set import body_points
from tests.support.raw_data import OPTIONS, WALK1, WALK1_FORCES, WBDS01, WBDS01_GRF

#: Stated agreement of marker-based events with the plates, in frames (150 Hz).
HEEL_STRIKE_TOLERANCE_FRAMES = 3.0


TOE_OFF_TOLERANCE_FRAMES = 3.0


def _events_and_plates(markers_path: Path, forces_path: Path) -> tuple:
    trial = read_marker_trial(markers_path)
    forces = read_force_trial(forces_path, trial)
    analysis = analyse_trial(0, trial, forces, OPTIONS, body_points(trial))
    sag = {k: to_sagittal(v, analysis.direction) for k, v in analysis.points.items()}
    contacts = plate_events.plate_contacts(forces, 20.0, trial.time, {s: sag[f"{s}.heel"][:, 1] for s in "RL"})
    return trial, analysis, sag, contacts


@pytest.mark.parametrize("markers_path, forces_path, pairs", [(WBDS01, WBDS01_GRF, 3), (WALK1, WALK1_FORCES, 4)])
def test_marker_heel_strikes_agree_with_plates(markers_path: Path, forces_path: Path, pairs: int) -> None:
    trial, analysis, _, _ = _events_and_plates(markers_path, forces_path)
    matched = plate_events.match_strikes(analysis.plate_strikes, analysis.marker_strikes, 0.1)
    assert len(matched) == pairs
    frames = np.array([(marker - plate) * trial.rate for _, plate, marker in matched])
    assert np.abs(frames).max() <= HEEL_STRIKE_TOLERANCE_FRAMES, frames


def test_toe_off_agrees_with_plates() -> None:
    """walk1: each of plates 6, 5, 3 carries one foot only; the contact ends at its toe-off."""
    trial, analysis, sag, contacts = _events_and_plates(WALK1, WALK1_FORCES)
    checked = 0
    for c in contacts:
        other = [t for t, leg in analysis.marker_strikes if leg != c.leg and c.start < t < c.end]
        if other and c.end < trial.duration - 0.1:
            toe_off = gait_events.toe_off_after(trial.time, sag[f"{c.leg}.toe"][:, 1], other[-1], 0.015)
            assert abs(toe_off - c.end) * trial.rate <= TOE_OFF_TOLERANCE_FRAMES
            checked += 1
    assert checked == 3
