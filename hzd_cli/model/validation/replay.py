"""PD tracking replay of an exported step in MuJoCo, state-based through tau, Zhao (54)-(55).

At every physics step the robot's phase tau(q) = (y_sa(q) - y_sa(q+)) / v_hip is computed
from the engine's state in canonical labels, the exported step gives q_d(tau), v_d(tau)
and u_ff(tau), and each actuator (its length L = b^T q) gets

    u = u_ff(tau) - k_p (L - b^T q_d(tau)) - k_d (dL/dt - b^T v_d(tau))      (54), (55)

as MuJoCo's affine actuator ctrl - k_p L - k_d dL/dt with ctrl = u_ff + k_p b^T q_d +
k_d b^T v_d (the derivative term implicit in the integrator), clamped to the torque limit.
With ``pd``, u_ff = 0 (Zhao's pure PD law (54)). With ``io`` the actuators carry no PD bias
and get the human-inspired controller's torques, Ames (17) / Zhao (32), (34), evaluated on
hzd's model at the engine's state (:class:`HumanInspiredFeedback`): the closed loop whose
Poincare stability ``hzd stability`` computes, PD tracking (54) being another one.

A step ends when the canonical swing foot's guard point (the last domain's height guard)
touches the ground after having left it and past mid-phase; then the labels swap (Ames
(8)) and tau restarts. The run ends after the requested steps, or at a fall (the hip below
a fraction of its lowest height on the exported step), a slip (a contact point moving more
than ``slip_limit`` along the ground while it touches it), a stall (no strike within
``stall_factor`` step times) or a stumble (a step shorter than ``stumble_fraction`` of the
exported one: the swing foot came down early).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hzd_cli.errors import RobotModelError, SingularDecouplingError
from hzd_cli.model.control.joint_trajectory import JointTrajectory
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.jet import value_of
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.validation.contact_sensing import ContactReading, ContactSensor
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.human_inspired_feedback import HumanInspiredFeedback
from hzd_cli.model.validation.mujoco_model import MujocoRobot
from hzd_cli.model.validation.phase_schedule import PhaseSchedule
from hzd_cli.model.validation.position_kinematics import PositionKinematics
from hzd_cli.model.validation.stance_labels import StanceLabels

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class ReplaySettings:
    """How a replay runs and when it stops.

    Attributes:
        steps: Steps to walk (foot strikes after the first).
        kp: Proportional gain k_p [N m/rad] (as the model's actuators were built; 0 for ``io``).
        kd: Derivative gain k_d [N m s/rad] (likewise).
        controller: ``pd+ff`` (54) with the exported feed-forward torques u_ff(tau), ``pd``
            (without them) or ``io`` (the gait's human-inspired controller on hzd's model).
        slip_limit: Largest travel of a touching contact point along the ground [m].
        fall_fraction: A fall is the hip below this fraction of its lowest exported height.
        stall_factor: A stall is no foot strike within this many exported step times.
        stumble_fraction: A stumble is a step shorter than this fraction of the exported step.
    """

    steps: int
    kp: float
    kd: float
    controller: str = "pd+ff"
    slip_limit: float = 0.01
    fall_fraction: float = 0.5
    stall_factor: float = 2.0
    stumble_fraction: float = 0.5


@dataclass(frozen=True)
class Strike:
    """A foot strike: time [s], canonical configuration just before it (nq,), the physical point role."""

    time: float
    q: np.ndarray
    role: str


@dataclass
class ReplayRecord:
    """Every physics step of a replay (N samples) and how it ended.

    Attributes:
        t: Time (N,) [s]. q, v: Physical state (N, nq), (N, nv).
        step: Step of each sample (N,): 0 before the first strike, k during step k.
        tau: Phase (N,) [s]; domain: index of the exported part tracked (N,).
        error: Tracking error b^T (q_c - q_d) per canonical actuator (N, m) [rad].
        torque: Actuator torque per canonical actuator (N, m) [N m]; feedforward: u_ff (N, m).
        normal_force, depth, slip: Per contact role (N, k) [N, m, m]: the normal force MuJoCo applied
            over the physics step from the sample, the penetration and slip at the sample; position,
            velocity (N, k, 2).
        closure: Largest |sum_j c_j q_j - const| of the loop closures (N,) [rad].
        roles: Contact roles (k,); actuators: canonical actuator names (m,).
        strikes: The foot strikes, the first at the start.
        outcome: ``walked``, ``fell``, ``slipped``, ``stalled``, ``stumbled`` or ``singular`` (the
            human-inspired controller's decoupling matrix); reason: one sentence.
    """

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    step: np.ndarray
    tau: np.ndarray
    domain: np.ndarray
    error: np.ndarray
    torque: np.ndarray
    feedforward: np.ndarray
    normal_force: np.ndarray
    depth: np.ndarray
    slip: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    closure: np.ndarray
    roles: tuple[str, ...]
    actuators: tuple[str, ...]
    strikes: list[Strike] = field(default_factory=list)
    outcome: str = "walked"
    reason: str = ""

    @property
    def steps_walked(self) -> int:
        """Completed steps: strikes after the first."""
        return max(len(self.strikes) - 1, 0)


@dataclass
class _Walk:
    """The replay's running state: labels parity, step, phase origin, strike arming, slip anchors."""

    odd: bool
    step: int
    tau_start: float
    armed: bool = True
    anchors: dict[int, float] = field(default_factory=dict)


class Replay:
    """Replays an exported step with PD tracking (or the human-inspired controller) on a MuJoCo copy.

    Args:
        engine: The MuJoCo copy (its actuators are the trajectory's, in its order).
        loop: hzd's closed loop of the gait with its human-inspired controllers (for y_sa, tau, the
            guard of the last domain, and the torques of ``io``).
        trajectory: The exported step (canonical labels).
        settings: Gains, stop criteria.
        on_step: Called with (steps done, time [s]) at each completed step (progress).
    """

    def __init__(self, engine: MujocoRobot, loop: ClosedLoop, trajectory: JointTrajectory,
                 settings: ReplaySettings, on_step: Callable[[int, float], None] = lambda step, time: None) -> None:
        if list(engine.actuators) != list(trajectory.actuators):
            raise ValueError("the engine's actuators are not the trajectory's")
        self.engine, self.loop, self.settings, self.on_step = engine, loop, settings, on_step
        self.robot = loop.robot
        self.schedule = PhaseSchedule(trajectory)
        self.labels = StanceLabels(self.robot, engine.columns)
        self.sensor = ContactSensor(engine)
        self.feedback = HumanInspiredFeedback(loop) if settings.controller == "io" else None
        self.velocity_output = output(loop.gait.velocity_output)
        self.guard_role = _strike_role(loop)
        self.step_time = trajectory.step_time
        heights = [self.robot.point_position(q, "hip")[1] for q in trajectory.q]
        self.hip_floor = settings.fall_fraction * float(min(heights))

    def run(self, x0: np.ndarray) -> ReplayRecord:
        """Walk from x0 (2 nq,), a state on the last domain's guard (the gait's fixed point)."""
        mj = mujoco_module()
        n = self.robot.nq
        data = self.engine.new_data()
        self.engine.hold_closures(x0[:n])
        self.engine.set_state(data, x0[:n], x0[n:])
        walk = _Walk(False, 0, self._y_sa(x0[:n]) - self.loop.gait.v_hip * self.schedule.tau_end)
        rows: dict[str, list] = {key: [] for key in _ROW_KEYS}
        strikes: list[Strike] = []
        closure0 = self.robot.closure_matrix @ x0[:n]
        outcome, reason = "walked", ""
        while len(strikes) <= self.settings.steps:
            mj.mj_step1(self.engine.model, data)            # kinematics and contacts of the current state
            q, v = self.engine.state(data)
            reading = self.sensor.read(data)
            tau = self._tau(q, walk)
            if self._strikes(reading, walk, tau):
                strikes.append(Strike(float(data.time), self.labels.canonical(q, walk.odd),
                                      self.labels.role(self.guard_role, walk.odd)))
                self._relabel(q, v, walk)
                tau = self._tau(q, walk)
                if walk.step > 1:
                    LOG.info("step %d/%d done at t = %.3f s", walk.step - 1, self.settings.steps, data.time)
                    self.on_step(walk.step - 1, float(data.time))
                if len(strikes) > self.settings.steps:
                    break
            time = float(data.time)
            try:
                sample = self._control(data, q, v, tau, walk)
            except SingularDecouplingError as error:
                outcome, reason = "singular", f"at t = {time:.3f} s: {error}"
                break
            mj.mj_step2(self.engine.model, data)            # forces of this state and ctrl, then integration
            slip = self._slip(reading, walk)
            self._append(rows, time, data, q, v, walk, sample, reading, self.sensor.normal_forces(data), slip,
                         np.max(np.abs(self.robot.closure_matrix @ q - closure0), initial=0.0))
            outcome, reason = self._stop(time, q, slip, strikes)
            if outcome != "walked":
                break
        return _record(rows, strikes, self.sensor.roles, tuple(self.engine.actuators), outcome, reason)

    # -- the control law (54) -------------------------------------------------
    def _y_sa(self, q: np.ndarray) -> float:
        """The velocity-modulating output y_sa(q) [m] (canonical q)."""
        return float(value_of(self.velocity_output(PositionKinematics(self.robot, q))))

    def _tau(self, q: np.ndarray, walk: _Walk) -> float:
        """tau(q) [s] of Ames (15) in canonical labels."""
        return (self._y_sa(self.labels.canonical(q, walk.odd)) - walk.tau_start) / self.loop.gait.v_hip

    def _control(self, data: Any, q: np.ndarray, v: np.ndarray, tau: float, walk: _Walk) -> dict[str, Any]:
        """Set ctrl for (54)-(55), or the human-inspired torques, at phase tau; returns the canonical
        tracking error, the nominal u_ff (the exported one; 0 for ``pd``) and the domain."""
        s = self.settings
        domain, q_d, v_d, u_ff = self.schedule.at(tau)
        B = self.engine.columns
        q_c = self.labels.canonical(q, walk.odd)
        if self.feedback is not None:
            u = self.feedback.torques(domain, q_c, self.labels.canonical(v, walk.odd), walk.tau_start)
            data.ctrl[:] = self.labels.to_physical(u, walk.odd)
        else:
            u_ff = u_ff if s.controller == "pd+ff" else np.zeros_like(u_ff)
            target = B @ self.labels.physical(q_d, walk.odd)
            rate = B @ self.labels.physical(v_d, walk.odd)
            data.ctrl[:] = self.labels.to_physical(u_ff, walk.odd) + s.kp * target + s.kd * rate
        return {"domain": domain, "error": B @ (q_c - q_d), "feedforward": u_ff, "tau": tau}

    # -- events ---------------------------------------------------------------
    def _strikes(self, reading: ContactReading, walk: _Walk, tau: float) -> bool:
        """Whether the canonical swing guard point strikes now (touching after having left the ground)."""
        k = reading.roles.index(self.labels.role(self.guard_role, walk.odd))
        if not reading.touching[k]:
            walk.armed = True
            return False
        return walk.armed and (walk.step == 0 or tau >= self.schedule.tau_mid)

    def _relabel(self, q: np.ndarray, v: np.ndarray, walk: _Walk) -> None:
        """A new step: swap the labels (Ames (8)) and restart tau at the new canonical state."""
        walk.odd, walk.step, walk.armed = not walk.odd, walk.step + 1, False
        x = np.concatenate([self.labels.canonical(q, walk.odd), self.labels.canonical(v, walk.odd)])
        walk.tau_start = self.loop.tau_start(x)

    def _slip(self, reading: ContactReading, walk: _Walk) -> np.ndarray:
        """Travel of each touching contact point along the ground since it touched down [m]."""
        slip = np.zeros(len(reading.roles))
        for k, touching in enumerate(reading.touching):
            x = float(reading.position[k, 0])
            if touching:
                slip[k] = abs(x - walk.anchors.setdefault(k, x))
            else:
                walk.anchors.pop(k, None)
        return slip

    def _stop(self, time: float, q: np.ndarray, slip: np.ndarray, strikes: list[Strike]) -> tuple[str, str]:
        s = self.settings
        hip = self.robot.point_position(q, "hip")[1]
        if hip < self.hip_floor:
            return "fell", f"the hip fell to {hip:.4f} m (below {self.hip_floor:.4f} m) at t = {time:.3f} s"
        if np.max(slip, initial=0.0) > s.slip_limit:
            role = self.sensor.roles[int(np.argmax(slip))]
            return "slipped", (f"contact point '{role}' slid {np.max(slip):.4f} m along the ground (limit "
                               f"{s.slip_limit} m) at t = {time:.3f} s")
        last = strikes[-1].time if strikes else 0.0
        if len(strikes) > 1 and last - strikes[-2].time < s.stumble_fraction * self.step_time:
            return "stumbled", (f"step {len(strikes) - 1} lasted {last - strikes[-2].time:.4f} s, less than "
                                f"{s.stumble_fraction:g} of the exported step ({self.step_time:.4f} s) at t = {last:.3f} s")
        if time - last > s.stall_factor * self.step_time:
            return "stalled", (f"no foot strike within {s.stall_factor:g} step times ({s.stall_factor * self.step_time:.3f}"
                               f" s) after t = {last:.3f} s")
        return "walked", ""

    def _append(self, rows: dict[str, list], time: float, data: Any, q: np.ndarray, v: np.ndarray, walk: _Walk,
                sample: dict[str, Any], reading: ContactReading, normal_force: np.ndarray, slip: np.ndarray,
                closure: float) -> None:
        """Record one sample; ``data`` has just made the step from it, so its actuator force and the
        contacts' ``normal_force`` (ContactSensor.normal_forces) are the sample's."""
        torque = self.labels.to_canonical(np.asarray(data.actuator_force, dtype=float).copy(), walk.odd)
        values = {"t": time, "q": q, "v": v, "step": walk.step, "tau": sample["tau"], "domain": sample["domain"],
                  "error": sample["error"], "torque": torque, "feedforward": sample["feedforward"],
                  "normal_force": normal_force, "depth": reading.depth, "slip": slip,
                  "position": reading.position, "velocity": reading.velocity, "closure": closure}
        for key, value in values.items():
            rows[key].append(value)


_ROW_KEYS = ("t", "q", "v", "step", "tau", "domain", "error", "torque", "feedforward", "normal_force", "depth", "slip",
             "position", "velocity", "closure")


def _strike_role(loop: ClosedLoop) -> str:
    """The point whose touch-down ends a step: the height guard of the last domain (swing heel or foot)."""
    kind, target = loop.system.domains[-1].spec.guard
    if kind != "height" or not loop.system.domains[-1].spec.relabel:
        raise RobotModelError("the last domain of the cycle must end at a foot strike (a height guard with "
                              "relabelling) to be replayed step by step", file=loop.robot.description.path,
                              name=f"hybrid.{loop.system.variant}")
    if target not in {c.point for c in loop.robot.description.contacts.values()}:
        raise RobotModelError(f"the strike point '{target}' has no contact in the YAML, so the engine cannot sense it",
                              file=loop.robot.description.path, name=f"hybrid.{loop.system.variant}")
    return target


def _record(rows: dict[str, list], strikes: list[Strike], roles: tuple[str, ...], actuators: tuple[str, ...],
            outcome: str, reason: str) -> ReplayRecord:
    arrays = {key: np.asarray(values) for key, values in rows.items()}
    return ReplayRecord(**arrays, roles=roles, actuators=actuators, strikes=strikes, outcome=outcome, reason=reason)
