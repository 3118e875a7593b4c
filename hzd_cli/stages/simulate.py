"""Stage ``simulate``: the closed-loop hybrid system over several steps (Ames (19)).

From the gait's fixed point (or the PHZD point of a hand-written gait), optionally
perturbed, the event-driven simulator integrates each domain to its guard, applies
impact and relabelling, and records states, outputs, inputs and contact forces. The
summary reports the quantities the papers discuss: max |y2| (partial HZD, Ames Fig. 6),
the convergence of y1, the largest joint velocity on the first and on the last step
(Ames Sect. 4 and 6: about 6 rad/s with PHZD, more than 12 rad/s without), admissibility.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InputDataError
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, closed_loop_of, load_gait, start_state
from hzd_cli.io.trajectory_file import read_trajectory
from hzd_cli.model.control.pd_tracking import PDTracking
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances, Trajectory
from hzd_cli.model.stability.poincare import Chart, section_point
from hzd_cli.stages.simulate_config import SimulateConfig


@dataclass
class SimulateResult:
    """A simulated run and its summary numbers."""

    spec: GaitSpec
    loop: ClosedLoop
    trajectory: Trajectory
    x0: np.ndarray
    seconds: float
    artifact: Path | None = None

    def metrics(self) -> dict[str, Any]:
        segs = self.trajectory.segments
        joints = slice(len(self.loop.robot.description.base), self.loop.robot.nv)
        n = self.loop.n

        def max_joint_speed(step: int) -> float:
            return float(max(np.max(np.abs(s.x[:, n:][:, joints])) for s in segs if s.step == step))

        last = segs[-1].step
        y2 = max(float(np.max(np.abs(s.samples["y2"]))) for s in segs)
        return {
            "steps": last + 1,
            "step_times": [float(t) for t in self.trajectory.step_times()],
            "max_abs_y2": y2,
            "y1_after_impact": [float(s.samples["y1"][0]) for s in segs if s.domain == 0],
            "y1_before_impact": [float(s.samples["y1"][-1]) for s in segs if s.relabels],
            "max_joint_speed_first_step": max_joint_speed(0),
            "max_joint_speed_last_step": max_joint_speed(last),
            "max_torque": float(max(np.max(np.abs(s.samples["u"])) if s.samples["u"].size else 0.0 for s in segs)),
            "min_normal_force": float(min(s.min_normal_force for s in segs)),
            "min_lift_off_speed": min((v for s in segs for v in s.lift_off.values()), default=None),
            "max_friction_ratio": float(max(s.max_friction_ratio for s in segs)),
            "torque_limit_ratio": self._torque_ratios(),
            "tracking_rms": self._tracking_rms(),
            "contact_violations": len(self.trajectory.violations),
            "first_contact_violation": str(self.trajectory.violations[0]) if self.trajectory.violations else None,
            "final_state_change": float(np.max(np.abs(self._normalized(self.trajectory.step_ends[-1])
                                                      - self._normalized(self.trajectory.step_ends[-2])))
                                        if len(self.trajectory.step_ends) > 1 else np.nan),
        }

    def _tracking_rms(self) -> dict[str, float] | None:
        """With PD tracking: rms over all samples of each actuated coordinate's error [rad]."""
        if not isinstance(self.loop.controllers[0], PDTracking):
            return None
        n, errors = self.loop.n, []
        for seg in self.trajectory.segments:
            controller = self.loop.controllers[seg.domain]
            for x, tau in zip(seg.x, seg.samples["tau"]):
                errors.append(controller.errors(RobotKinematics(self.loop.robot, x[:n], x[n:]), float(tau))[0])
        rms = np.sqrt(np.mean(np.square(errors), axis=0))
        return {name: float(r) for name, r in zip(self.loop.system.domains[0].actuators, rms)}

    def _torque_ratios(self) -> dict[str, float]:
        """Per actuator: largest |u| over the run divided by its limit (> 1: the limit is exceeded)."""
        ratios: dict[str, float] = {}
        for seg in self.trajectory.segments:
            domain = self.loop.system.domains[seg.domain]
            if seg.samples.get("u") is None or not seg.samples["u"].size:
                continue
            peaks = np.max(np.abs(seg.samples["u"]), axis=0) / domain.limits
            for name, ratio in zip(domain.actuators, peaks):
                ratios[name] = max(ratios.get(name, 0.0), float(ratio))
        return ratios

    def _normalized(self, x: np.ndarray) -> np.ndarray:
        x = x.copy()
        x[self.loop.robot.coordinate_index("base_x")] = 0.0
        return x

    def summary(self) -> dict[str, Any]:
        return {"stage": "simulate", "gait": str(self.spec.source), "epsilon": self.loop.epsilon,
                "seconds": self.seconds, **self.metrics(), "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        m = self.metrics()
        times = ", ".join(f"{t:.4f}" for t in m["step_times"])
        if m["contact_violations"]:
            verdict = (f"NOT admissible with unilateral contacts (simulated with pinned contacts): "
                       f"{m['contact_violations']} contact violations, first: {m['first_contact_violation']}")
        else:
            verdict = (f"admissible (stance normal force >= {m['min_normal_force']:.1f} N, max |F_x|/F_z = "
                       f"{m['max_friction_ratio']:.3f})")
        lines = [f"{m['steps']} steps of '{self.spec.robot.robot}' ({self.spec.actuation}), eps = {self.loop.epsilon:g}, "
                 f"{self.seconds:.2f} s: {verdict}",
                 f"step times [s]: {times}",
                 f"max |y2| over all steps: {m['max_abs_y2']:.3e}",
                 "y1 after each impact [m/s]: " + ", ".join(f"{y:+.2e}" for y in m["y1_after_impact"]),
                 "y1 before each impact [m/s]: " + ", ".join(f"{y:+.2e}" for y in m["y1_before_impact"]),
                 f"max joint speed: first step {m['max_joint_speed_first_step']:.2f} rad/s, last step "
                 f"{m['max_joint_speed_last_step']:.2f} rad/s; max |u| {m['max_torque']:.1f} N m",
                 f"change of the pre-impact state over the last step: {m['final_state_change']:.2e}"]
        if m["min_lift_off_speed"] is not None:
            lines.append(f"contacts released by the impacts rise at >= {m['min_lift_off_speed']:+.4f} m/s just after "
                         "them (< 0: into the ground, the impact model invalid)")
        if m["tracking_rms"] is not None:
            lines.append("PD tracking error rms [rad]: " + ", ".join(f"{k} {v:.2e}" for k, v in m["tracking_rms"].items()))
        over = {k: v for k, v in m["torque_limit_ratio"].items() if v > 1.0}
        if over:
            lines.append("torque limits exceeded: " + ", ".join(f"{k} by {v:.2f}x" for k, v in over.items()))
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        with write_artifact(path, "simulate", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(self.spec.to_dict(), sort_keys=False)
            h5.attrs["metrics_yaml"] = yaml.safe_dump(self.metrics(), sort_keys=False)
            h5.create_dataset("x0", data=self.x0)
            h5.create_dataset("coordinates", data=self.loop.robot.coordinates)
            h5.create_dataset("outputs", data=list(self.spec.gait.outputs))
            for k, seg in enumerate(self.trajectory.segments):
                g = h5.create_group(f"segments/{k:04d}")
                g.attrs.update({"step": seg.step, "domain": seg.domain, "tau_start": seg.tau_start,
                                "relabels": seg.relabels, "domain_name": self.loop.system.domains[seg.domain].name})
                g.create_dataset("t", data=seg.t)
                g.create_dataset("q", data=seg.x[:, :self.loop.n])
                g.create_dataset("v", data=seg.x[:, self.loop.n:])
                for key, values in seg.samples.items():
                    g.create_dataset(key, data=values)
                if seg.impact is not None:
                    g.create_dataset("impulse", data=seg.impact.impulse)


def perturbed(loop: ClosedLoop, x: np.ndarray, perturbations: list[str]) -> np.ndarray:
    """x with COORDINATE[_dot]=DELTA perturbations, projected onto the last domain's contacts, the
    loop closures and its guard: in the local coordinates of the unperturbed state's section (a
    chart built at the perturbed state would take its closure violation as the value to hold, and
    the flow, which keeps closures at the acceleration level, would carry it along forever)."""
    robot = loop.robot
    start = x
    x = x.copy()
    for item in perturbations:
        name, _, value = item.partition("=")
        velocity = name.endswith("_dot")
        coordinate = name[:-4] if velocity else name
        if coordinate not in robot.coordinates or not value:
            raise ConfigError(f"'{item}' is not COORDINATE=DELTA with a coordinate of {', '.join(robot.coordinates)}",
                              key="--perturb")
        try:
            delta = float(value)
        except ValueError:
            raise ConfigError(f"'{value}' is not a number", key="--perturb") from None
        x[robot.coordinate_index(coordinate) + (robot.nq if velocity else 0)] += delta
    if not perturbations:
        return x
    last = loop.system.domains[-1]
    chart = Chart.at(robot, last.contacts, start, section_point(last))
    return chart.state(chart.coordinates(x))


def pd_loop(loop: ClosedLoop, config: SimulateConfig) -> ClosedLoop:
    """The gait's hybrid system under PD tracking of an exported trajectory: in each domain of
    the cycle the law (54) on that domain's part of the trajectory."""
    if config.trajectory is None:
        raise ConfigError("--controller pd needs --trajectory TRAJ (write one with hzd export-trajectory)",
                          key="trajectory")
    traj = read_trajectory(config.trajectory)
    domains = loop.system.domains
    names = [d.name for d in domains]
    same = (traj.coordinates == loop.robot.coordinates
            and all(list(d.actuators) == traj.actuators for d in domains)
            and (traj.domain_names == names if len(domains) > 1 else len(traj.domain_names) <= 1))
    if not same:
        raise InputDataError("the trajectory was exported for other actuators, coordinates or domains than this "
                             "gait's", file=config.trajectory, hint="export it from the same gait")
    try:
        parts = [traj.of_domain(i) for i in range(len(domains))]
    except ValueError as error:
        raise InputDataError(str(error), file=config.trajectory, hint="export it again at a higher --rate") from None
    controllers = [PDTracking(part, d.B, config.kp, config.kd, config.feedforward) for part, d in zip(parts, domains)]
    return ClosedLoop(loop.system, loop.gait, loop.epsilon, controllers=controllers)


def run_simulate(config: SimulateConfig) -> SimulateResult:
    """The ``simulate`` stage."""
    if config.steps < 1:
        raise ConfigError("must be at least 1", key="steps")
    spec = load_gait(config.gait)
    loop = closed_loop_of(spec, config.epsilon)
    if config.controller == "pd":
        loop = pd_loop(loop, config)
    x0 = perturbed(loop, start_state(spec, loop), config.perturb)
    sim = Simulator(loop, Tolerances(config.rtol, config.atol), enforce_friction=config.friction,
                    unilateral=config.unilateral)
    t0 = time.perf_counter()
    trajectory = sim.run(x0, config.steps)
    result = SimulateResult(spec, loop, trajectory, x0, time.perf_counter() - t0)
    path = config.output or Path("out") / f"{Path(config.gait).stem}.simulate.h5"
    result.write(path, as_dict(config), {"gait": config.gait})
    result.artifact = path
    return result
