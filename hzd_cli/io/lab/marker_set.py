"""The default marker set: the ``fukuchi`` preset of :mod:`hzd_cli.io.lab.marker_map_file`.

Joint points are lateral skin markers, as the LED-at-the-joint setup of Ames 2011
(``hzd_cli/io/lab/marker_maps/fukuchi.yaml``): hip = greater trochanter ``GTR``, knee =
lateral epicondyle ``Knee``, ankle = lateral malleolus ``Ankle``; heel = ``Heel``; toe =
midpoint of ``MT1`` and ``MT5``; the pelvis is the line from the PSIS midpoint to the
ASIS midpoint, and its centre is the mean of the four spines. Other marker sets are
named with ``--markers`` (a preset or a YAML file).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.human import body_points as mapped
from hzd_cli.human.trials import MarkerTrial
from hzd_cli.io.lab.marker_map_file import load_marker_map

DEFAULT_MAP = "fukuchi"
DESCRIPTION = load_marker_map(DEFAULT_MAP).description


def body_points(trial: MarkerTrial) -> dict[str, np.ndarray]:
    """Body points of a trial with the default marker set (see
    :func:`hzd_cli.human.body_points.body_points`; the trial must not need cutting)."""
    points, cut, _ = mapped.body_points(trial, load_marker_map(DEFAULT_MAP))
    if cut.frames != trial.frames:
        raise ValueError("the trial has frames without the needed markers at its ends; use body_points.body_points")
    return points
