"""One trial from raw markers (and plates) to its steps.

Order: body points -> low-pass filter -> walking direction -> sagittal projection ->
segment pitches -> heel strikes (markers, and plates when given) -> steps between
alternating heel strikes, each with its resampled angles, speed and events.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human import gait_events, plate_events
from hzd_cli.human.filtering import lowpass, min_frames
from hzd_cli.human.marker_map import SIDES
from hzd_cli.human.sagittal import forward_travel, to_sagittal, walking_direction
from hzd_cli.human.segment_angles import segment_pitches, stance_angles
from hzd_cli.human.steps import Step, cut_steps, first_within, resample
from hzd_cli.human.treadmill import belt_speed, treadmill_direction
from hzd_cli.human.trials import ForceTrial, MarkerTrial

#: A trial whose pelvis travels less than this is not walking, in [m].
MIN_TRAVEL_M = 0.3
#: A trial shorter than this cannot hold a step, in [s].
MIN_DURATION_S = 0.3
#: Event names of a step (times from its heel strike).
EVENTS = ("swing_toe_off", "stance_foot_flat", "stance_heel_lift")


@dataclass
class TrialOptions:
    """Processing options of a trial (see :class:`hzd_cli.stages.prepare_data.PrepareDataConfig`)."""

    cutoff_hz: float
    samples: int
    heel_strike: str
    force_threshold: float
    toe_clearance: float
    foot_rate_threshold: float


@dataclass
class TrialAnalysis:
    """Everything the stage keeps of one trial.

    Attributes:
        markers: The marker trial.
        forces: Its force trial, or None.
        direction: Walking direction, shape (3,), lab frame, unit.
        points: Filtered body points, each shape (N, 3), [m], lab frame.
        marker_strikes: Heel strikes from the markers, (time [s], leg).
        plate_strikes: Heel strikes from the plates, (time [s], leg); empty without plates.
        strikes: The heel strikes of the chosen method, the steps' bounds.
        steps: The complete steps.
        treadmill: True if the pelvis stayed in place (:mod:`hzd_cli.human.treadmill`).
    """

    markers: MarkerTrial
    forces: ForceTrial | None
    direction: np.ndarray
    points: dict[str, np.ndarray]
    marker_strikes: list[tuple[float, str]]
    plate_strikes: list[tuple[float, str]]
    strikes: list[tuple[float, str]]
    steps: list[Step]
    treadmill: bool = False


def analyse_trial(index: int, markers: MarkerTrial, forces: ForceTrial | None,
                  options: TrialOptions, raw_points: dict[str, np.ndarray]) -> TrialAnalysis:
    """Analyse one trial (see module docstring).

    Args:
        raw_points: The trial's body points (:func:`hzd_cli.human.body_points.body_points`),
            unfiltered.

    Raises:
        InputDataError: too short, not walking, no heel strike, or no complete step.
    """
    _check_length(markers)
    rate, time = markers.rate, markers.time
    points = {k: lowpass(v, rate, options.cutoff_hz) for k, v in raw_points.items()}
    direction = walking_direction(points["pelvis"])
    travel = forward_travel(points["pelvis"], direction)
    on_treadmill = travel < MIN_TRAVEL_M
    if on_treadmill:
        found = treadmill_direction(points)
        if found is None:
            raise InputDataError(f"no detectable heel strike: the pelvis travels only {travel:.2f} m and the heels "
                                 "do not swing (a standing or calibration trial?)", file=markers.path,
                                 hint="pass walking trials with at least one step from heel strike to heel strike")
        direction = found
    sagittal = {k: to_sagittal(v, direction) for k, v in points.items()}
    marker_strikes = sorted((float(t), leg) for leg in SIDES
                            for t in gait_events.heel_strikes(sagittal[f"{leg}.heel"], sagittal["pelvis"], rate))
    plate_strikes: list[tuple[float, str]] = []
    if forces is not None:
        heights = {leg: sagittal[f"{leg}.heel"][:, 1] for leg in SIDES}
        plate_strikes = plate_events.plate_heel_strikes(
            plate_events.plate_contacts(forces, options.force_threshold, time, heights))
    strikes = plate_strikes if options.heel_strike == "forces" else marker_strikes
    bounds = _step_bounds(markers, forces, strikes, options.heel_strike)
    pitches = segment_pitches(sagittal)
    steps = [_make_step(index, bound, time, sagittal, pitches, options) for bound in bounds]
    if on_treadmill:
        for step in steps:
            step.speed += belt_speed(time, sagittal[f"{step.stance}.ankle"][:, 0], step.start, step.end)
    return TrialAnalysis(markers, forces, direction, points, marker_strikes, plate_strikes, strikes, steps,
                         on_treadmill)


def _make_step(index: int, bound: tuple[float, float, str], time: np.ndarray, sagittal: dict[str, np.ndarray],
               pitches: dict[str, np.ndarray], options: TrialOptions) -> Step:
    """One step: resampled stance/swing angles, pelvis speed and events (times from its start)."""
    start, end, stance = bound
    step = Step(index, stance, start, end)
    step.angles = resample(time, stance_angles(pitches, stance), start, end, options.samples)
    pelvis_x = np.interp([start, end], time, sagittal["pelvis"][:, 0])
    step.speed = float((pelvis_x[1] - pelvis_x[0]) / step.duration)
    swing_toe = sagittal[f"{_other(stance)}.toe"][:, 1]
    toe_off = gait_events.toe_off_after(time, swing_toe, start, options.toe_clearance)
    flat, lift = gait_events.foot_flat_and_heel_lift(time, pitches[f"{stance}.foot"], start,
                                                     options.foot_rate_threshold)
    step.events = {name: first_within(np.array([t]), start, end)
                   for name, t in zip(EVENTS, (toe_off, flat, lift))}
    return step


def _check_length(markers: MarkerTrial) -> None:
    if markers.frames < min_frames() or markers.duration < MIN_DURATION_S:
        raise InputDataError(f"has only {markers.frames} frames ({markers.duration:.3f} s): no heel strike can "
                             "be detected in so short a trial", file=markers.path,
                             hint="a step lasts about 0.5 s; pass a trial with at least two heel strikes")


def _step_bounds(markers: MarkerTrial, forces: ForceTrial | None, strikes: list[tuple[float, str]],
                 method: str) -> list[tuple[float, float, str]]:
    """Steps between the strikes, or an InputDataError that says why there are none."""
    where = forces.path if method == "forces" and forces is not None else markers.path
    if not strikes:
        raise InputDataError(f"no detectable heel strike ({method})", file=where,
                             hint="the trial must show the heel moving ahead of the pelvis and landing; "
                                  "pass a walking trial")
    bounds = cut_steps(strikes)
    if not bounds:
        found = ", ".join(f"{leg} {t:.3f} s" for t, leg in strikes)
        raise InputDataError(f"no complete step: the heel strikes ({method}) are {found}; a step needs a "
                             "heel strike of one leg followed by one of the other", file=where,
                             hint="pass a longer trial")
    return bounds


def _other(side: str) -> str:
    return "L" if side == "R" else "R"
