"""The figures of a replay, per step and over the walk, beside hzd's own steps.

Per step: duration and hip advance against hzd's, the largest difference of the segment
pitches (the YAML's segments and feet) at the closing strike, the tracking error rms (Zhao (54)'s e = b^T (q - q_d)), the
largest torque, the largest slip and penetration of a contact, and the impact's duration:
from the striking point's touch-down until its vertical speed has fallen below
``IMPACT_SETTLED`` of its touch-down speed (the rigid model's impact takes no time); and the
duration as hzd walks the step from the engine's states at its strike, which splits the
difference from hzd's step into what it inherited, its strike and its flow (:mod:`step_attribution`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hzd_cli.model.robot.robot import Robot
from hzd_cli.model.validation.position_kinematics import PositionKinematics
from hzd_cli.model.validation.replay import ReplayRecord
from hzd_cli.model.validation.step_attribution import StepAttribution
from hzd_cli.model.validation.step_figures import StepFigures, figures_of_strikes

#: An impact has settled when the striking point moves down at less than this fraction of its touch-down speed.
IMPACT_SETTLED = 0.05


@dataclass(frozen=True)
class StepTable:
    """One row per compared step k = 1..N (columns of length N).

    Attributes:
        time, hzd_time: Step durations [s]; length, hzd_length: hip advance [m].
        angle_difference: Largest difference of a segment pitch (YAML segments and feet) at the
            closing strike [rad].
        tracking_rms: Largest per-actuator rms of the tracking error over the step [rad].
        feedback_rms: Largest per-actuator rms of (torque - u_ff) over the step [N m].
        max_torque: Largest |torque| [N m]; slip: largest slip of a touching point [m];
        penetration: largest penetration [m]; impact_duration: of the opening strike [s].
        pre_time, rest_time: The step as hzd's closed loop walks it from the engine's state just before
            its opening strike and from the engine's state just after it [s]
            (:mod:`~hzd_cli.model.validation.step_attribution`; NaN where that flow does not end the step).
    """

    time: np.ndarray
    hzd_time: np.ndarray
    length: np.ndarray
    hzd_length: np.ndarray
    angle_difference: np.ndarray
    tracking_rms: np.ndarray
    feedback_rms: np.ndarray
    max_torque: np.ndarray
    slip: np.ndarray
    penetration: np.ndarray
    impact_duration: np.ndarray
    pre_time: np.ndarray
    rest_time: np.ndarray

    def columns(self) -> dict[str, np.ndarray]:
        return dict(self.__dict__)


@dataclass(frozen=True)
class ValidationSummary:
    """The walk's verdict and figures.

    Attributes:
        steps: Steps asked for; walked: completed; outcome, reason: from the replay.
        table: Per-step comparison (the steps both walks have).
        tracking_rms: Per canonical actuator over all completed steps [rad].
        feedback_rms: Per actuator rms of torque - u_ff [N m]; max_torque: per actuator [N m];
        torque_ratio: max_torque / limit per actuator.
        max_slip, max_penetration [m]; impact_duration: mean and max over strikes [s];
        max_closure_violation: largest loop-closure violation [rad];
        max_time_difference: largest |T - T_hzd| / T_hzd over the compared steps;
        shares: The largest |share| / T_hzd over the compared steps of the step time's difference T - T_hzd
            that the step inherited (T_pre - T_hzd), that its strike made (T_rest - T_pre) and its flow
            (T - T_rest) (NaN where no step has the times);
        passed: walked every step, no fall, no slip, every step time within ``stride_tolerance``.
    """

    steps: int
    walked: int
    outcome: str
    reason: str
    table: StepTable
    tracking_rms: dict[str, float]
    feedback_rms: dict[str, float]
    max_torque: dict[str, float]
    torque_ratio: dict[str, float]
    max_slip: float
    max_penetration: float
    impact_duration: tuple[float, float]
    max_closure_violation: float
    max_time_difference: float
    shares: dict[str, float]
    stride_tolerance: float
    passed: bool

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping (YAML/JSON-safe)."""
        data = {k: v for k, v in self.__dict__.items() if k != "table"}
        data["impact_duration"] = {"mean": self.impact_duration[0], "max": self.impact_duration[1]}
        data["table"] = {k: [float(x) for x in v] for k, v in self.table.columns().items()}
        return data


def summarize(robot: Robot, record: ReplayRecord, hzd: StepFigures, limits: np.ndarray, steps: int,
              stride_tolerance: float, attribution: StepAttribution) -> ValidationSummary:
    """The summary of ``record`` against hzd's steps; ``limits`` (m,) are the actuators' torque limits [N m];
    ``attribution`` hzd's steps from the engine's states at each strike."""
    strikes = record.strikes
    engine = figures_of_strikes(robot, np.array([s.time for s in strikes]), np.array([s.q for s in strikes])) \
        if len(strikes) > 1 else StepFigures(np.zeros(0), np.zeros(0), np.zeros((0, robot.nq)))
    table = _table(robot, record, engine, hzd, attribution)
    done = (record.step >= 1) & (record.step <= record.steps_walked)
    names = record.actuators
    rms = _per_actuator(names, np.sqrt(np.mean(record.error[done] ** 2, axis=0)) if done.any() else None)
    feedback = record.torque - record.feedforward
    feedback_rms = _per_actuator(names, np.sqrt(np.mean(feedback[done] ** 2, axis=0)) if done.any() else None)
    peak = np.max(np.abs(record.torque), axis=0)
    durations = table.impact_duration[np.isfinite(table.impact_duration)]
    time_difference = np.abs(table.time - table.hzd_time) / table.hzd_time if len(table.time) else np.array([np.inf])
    passed = record.outcome == "walked" and record.steps_walked >= steps and bool(np.all(time_difference
                                                                                          <= stride_tolerance))
    return ValidationSummary(
        steps, record.steps_walked, record.outcome, record.reason, table, rms, feedback_rms,
        _per_actuator(names, peak), _per_actuator(names, peak / limits), float(np.max(record.slip, initial=0.0)),
        float(np.max(record.depth, initial=0.0)),
        (float(np.mean(durations)) if durations.size else float("nan"),
         float(np.max(durations)) if durations.size else float("nan")),
        float(np.max(record.closure, initial=0.0)), float(np.max(time_difference, initial=0.0)),
        shares_of(table), stride_tolerance, passed)


def _table(robot: Robot, record: ReplayRecord, engine: StepFigures, hzd: StepFigures,
           attribution: StepAttribution) -> StepTable:
    count = min(len(engine), len(hzd))
    rows = [_step_row(record, k) for k in range(1, count + 1)]
    column = (lambda i: np.array([r[i] for r in rows])) if rows else (lambda i: np.zeros(0))
    difference = np.array([np.max(np.abs(segment_pitches(robot, a) - segment_pitches(robot, b)))
                           for a, b in zip(engine.pre_impact[:count], hzd.pre_impact[:count])])
    return StepTable(engine.times[:count], hzd.times[:count], engine.lengths[:count], hzd.lengths[:count], difference,
                     column(0), column(1), column(2), column(3), column(4), column(5), attribution.pre[:count],
                     attribution.rest[:count])


def shares_of(table: StepTable) -> dict[str, float]:
    """The largest |inherited|, |strike| and |flow| share of T - T_hzd over the steps, each / T_hzd."""
    parts = {"inherited": table.pre_time - table.hzd_time, "strike": table.rest_time - table.pre_time,
             "flow": table.time - table.rest_time}
    out = {}
    for name, part in parts.items():
        finite = np.abs(part / table.hzd_time)[np.isfinite(part)]
        out[name] = float(np.max(finite)) if finite.size else float("nan")
    return out


def segment_pitches(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Pitches of the YAML's segments and feet at configuration q (nq,) [rad]."""
    kin = PositionKinematics(robot, q)
    return np.array([kin.pitch(name) for name in (*robot.description.segments, *robot.description.feet)])


def _step_row(record: ReplayRecord, k: int) -> tuple[float, ...]:
    """tracking rms, feedback rms, max torque, slip, penetration, impact duration of step k."""
    inside = record.step == k
    error, torque = record.error[inside], record.torque[inside]
    feedback = torque - record.feedforward[inside]
    return (float(np.max(np.sqrt(np.mean(error ** 2, axis=0)))), float(np.max(np.sqrt(np.mean(feedback ** 2, axis=0)))),
            float(np.max(np.abs(torque))), float(np.max(record.slip[inside])), float(np.max(record.depth[inside])),
            impact_duration(record, k - 1))


def impact_duration(record: ReplayRecord, strike: int) -> float:
    """Seconds from strike ``strike``'s touch-down until the striking point moves down at less than
    IMPACT_SETTLED of its touch-down speed (NaN if it never does before the next strike)."""
    hit = record.strikes[strike]
    k = record.roles.index(hit.role)
    after = np.flatnonzero(record.t >= hit.time)
    if after.size == 0:
        return float("nan")
    speed = -record.velocity[after, k, 1]
    settled = np.flatnonzero(speed <= IMPACT_SETTLED * max(speed[0], 0.0))
    end = record.strikes[strike + 1].time if strike + 1 < len(record.strikes) else record.t[-1]
    if settled.size == 0 or record.t[after[settled[0]]] > end:
        return float("nan")
    return float(record.t[after[settled[0]]] - hit.time)


def _per_actuator(names: tuple[str, ...], values: np.ndarray | None) -> dict[str, float]:
    if values is None:
        return {name: float("nan") for name in names}
    return {name: float(v) for name, v in zip(names, values)}
