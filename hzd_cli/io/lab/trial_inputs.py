"""One trial's inputs as the stage needs them: markers, forces and body points.

Picks the reader by file type (Fukuchi ``.txt``, ``.trc``, ``.c3d``, or an OpenSim IK
``.mot``/``.sto`` with ``angles="opensim"``), the force source (a force file given with
``--forces``: Fukuchi ``*grf.txt``, BMClab ``.forces``, OpenSim GRF ``.mot``/``.sto``,
``.c3d``; else a C3D trial's own plates), computes the body points through the marker
map (and the static calibration), and puts the forces on the marker trial's clock
(:func:`hzd_cli.human.force_clock.on_marker_clock`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.body_points import MAX_GAP_S, body_points
from hzd_cli.human.clusters import StaticCalibration
from hzd_cli.human.force_clock import on_marker_clock
from hzd_cli.human.gap_filling import GapReport
from hzd_cli.human.marker_map import MarkerMap
from hzd_cli.human.opensim_angles import virtual_marker_trial
from hzd_cli.human.trials import ForceTrial, MarkerTrial
from hzd_cli.io.lab.force_files import read_force_trial
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.opensim_file import read_grf, read_opensim_table

@dataclass
class TrialSettings:
    """How to read the trials (see :class:`hzd_cli.stages.prepare_data.PrepareDataConfig`).

    Attributes:
        marker_map: The marker map of marker trials.
        calibration: Static calibration of the clusters, or None.
        max_gap_s: Longest gap interpolated, in [s].
        vertical_axis: Vertical axis of the files (``"Z"``, ``"-Y"``...), None = the format's.
        angles: ``"opensim"`` if the trials are IK angle files, else None.
        lengths: (L_t, L_c) in [m] for angle files.
    """

    marker_map: MarkerMap
    calibration: StaticCalibration | None = None
    max_gap_s: float = MAX_GAP_S
    vertical_axis: str | None = None
    angles: str | None = None
    lengths: tuple[float, float] | None = None


@dataclass
class TrialInputs:
    """A trial ready for :func:`hzd_cli.human.trial_analysis.analyse_trial`.

    Attributes:
        markers: The marker trial (virtual markers for angle files), cut to the frames
            where every needed marker exists.
        forces: Its vertical plate forces on the marker clock, or None.
        points: Unfiltered body points, each shape (N, 3), [m].
        gaps: What was cut and filled.
    """

    markers: MarkerTrial
    forces: ForceTrial | None
    points: dict[str, np.ndarray]
    gaps: GapReport


def read_trial_markers(path: Path, settings: TrialSettings) -> tuple[MarkerTrial, MarkerMap]:
    """The marker trial of a file and the map that reads it."""
    if settings.angles == "opensim":
        if settings.lengths is None:
            raise InputDataError("joint angles need the segment lengths", file=path,
                                 hint="give --thigh-length and --calf-length, or a --static trial with --markers")
        return virtual_marker_trial(read_opensim_table(path), *settings.lengths)
    return read_marker_trial(path, settings.vertical_axis), settings.marker_map


def load_trial(path: Path, force_path: Path | None, settings: TrialSettings) -> TrialInputs:
    """Read a trial and its forces and compute its body points (see module docstring)."""
    raw, marker_map = read_trial_markers(path, settings)
    forces = _read_forces(force_path, raw, settings.vertical_axis)
    calibration = None if settings.angles else settings.calibration
    points, markers, gaps = body_points(raw, marker_map, calibration, settings.max_gap_s)
    if forces is not None:
        forces = on_marker_clock(forces, markers)
    return TrialInputs(markers, forces, points, gaps)


def _read_forces(force_path: Path | None, markers: MarkerTrial, vertical: str | None) -> ForceTrial | None:
    if force_path is None:
        if markers.path.suffix.lower() != ".c3d":
            return None
        force_path = markers.path
    suffix = force_path.suffix.lower()
    if suffix in (".mot", ".sto"):
        return read_grf(force_path)
    if suffix == ".c3d":
        from hzd_cli.io.lab.c3d_file import read_c3d_forces

        return read_c3d_forces(force_path, vertical)
    return read_force_trial(force_path, markers)
