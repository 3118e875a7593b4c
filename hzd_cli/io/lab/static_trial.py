"""The standing (static) trial: cluster calibration for marker trials, segment lengths for angles.

With marker trials, ``--static`` calibrates the marker map's clusters
(:func:`hzd_cli.human.clusters.calibrate`). With joint-angle trials, which have no
markers, it gives the segment lengths instead: L_t and L_c as in
:mod:`hzd_cli.human.anthropometry`, from the static trial's body points through the map.
"""

from __future__ import annotations

from pathlib import Path

from hzd_cli.errors import ConfigError
from hzd_cli.human.anthropometry import segment_length
from hzd_cli.human.body_points import body_points
from hzd_cli.human.clusters import calibrate
from hzd_cli.human.marker_map import MarkerMap
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.trial_inputs import TrialSettings


def static_settings(static: Path | None, marker_map: MarkerMap, max_gap_s: float, vertical: str | None,
                    angles: str | None, lengths: tuple[float, float] | None) -> TrialSettings:
    """How to read the trials, with the static trial's calibration or lengths.

    Raises:
        ConfigError: angle trials without segment lengths.
        InputDataError: the static trial lacks a marker the map needs.
    """
    settings = TrialSettings(marker_map, None, max_gap_s, vertical, angles, lengths)
    if static is None:
        if angles and lengths is None:
            raise ConfigError("joint angles need the segment lengths", key="--thigh-length",
                              hint="give --thigh-length and --calf-length, or a --static trial with --markers")
        return settings
    trial = read_marker_trial(static, vertical)
    if angles:
        if lengths is None:
            points, _, _ = body_points(trial, marker_map, None, max_gap_s)
            settings.lengths = segment_length([points], "hip", "knee"), segment_length([points], "knee", "ankle")
        return settings
    settings.calibration = calibrate(trial, marker_map)
    return settings
