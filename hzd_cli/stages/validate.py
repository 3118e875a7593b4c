"""Stage ``validate``: replay an exported gait in an independent engine (MuJoCo) and compare.

hzd's optimizer, simulator and Poincare map share one model (rigid holonomic contacts,
plastic impacts); an error common to them passes every internal check. This stage
builds a MuJoCo copy of the robot from its URDF and YAML (soft contacts with Coulomb
friction, springs, closures as equality constraints, torque limits), plays the gait's
exported step with joint PD (and feed-forward) tracking state-based through tau, as
``hzd simulate --controller pd`` does (Zhao (54)-(55)), or applies the gait's human-inspired
controller evaluated on hzd's model at the engine's state (``--controller io``), and sets its steps beside those
of hzd's own simulation of the gait. It writes the ``validation`` artifact and, with
``--video``, an offscreen-rendered animation.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InputDataError
from hzd_cli.io.artifact import artifact_kind, read_artifact, write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, closed_loop_of, load_gait, start_state
from hzd_cli.io.strict_yaml import parse_yaml, read_text
from hzd_cli.io.trajectory_file import read_trajectory
from hzd_cli.io.video_file import check_video_target, write_video
from hzd_cli.model.control.joint_trajectory import JointTrajectory
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.engine_settings import EngineSettings
from hzd_cli.model.validation.mujoco_model import build_mujoco_robot
from hzd_cli.model.validation.replay import Replay, ReplayRecord, ReplaySettings
from hzd_cli.model.validation.step_attribution import SETTLE, attribute_steps
from hzd_cli.model.validation.step_figures import (
    StepFigures,
    figures_of_strikes,
    hzd_steps,
)
from hzd_cli.model.validation.validation_summary import ValidationSummary, summarize
from hzd_cli.model.validation.video_frames import check_rendering, render_frames
from hzd_cli.model.zero_dynamics.reconstruction import integrate_cycle, reconstruct_step
from hzd_cli.stages.validate_config import ValidateConfig
from hzd_cli.stages.validate_report import report_lines

log = logging.getLogger(__name__)

#: Frames per second of the animation.
VIDEO_FPS = 30.0


@dataclass
class ValidateResult:
    """A replay, its summary against hzd's steps, and the files written."""

    spec: GaitSpec
    loop: ClosedLoop
    record: ReplayRecord
    summary_: ValidationSummary
    reference: str
    config: ValidateConfig
    settings: EngineSettings
    seconds: float
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        return {"stage": "validate", "engine": f"mujoco {mujoco_module().__version__}", "source": str(self.config.source),
                "robot": self.spec.robot.robot, "controller": self.config.controller, "reference": self.reference,
                "seconds": self.seconds, **self.summary_.to_dict(), "artifact": str(self.artifact) if self.artifact
                else None, "video": str(self.config.video) if self.config.video else None}

    def report(self) -> str:
        return "\n".join(report_lines(self) + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path) -> None:
        inputs = {"source": self.config.source} | ({"gait": self.config.gait} if self.config.gait else {}) \
            | ({"reference": self.config.reference} if self.config.reference else {})
        with write_artifact(path, "validation", config=as_dict(self.config), inputs=inputs) as h5:
            _write_validation(h5, self)


def run_validate(config: ValidateConfig) -> ValidateResult:
    """The ``validate`` stage."""
    _check(config)
    spec, trajectory = _inputs(config)
    loop = closed_loop_of(spec)
    trajectory = trajectory if trajectory is not None else _export(loop, spec, config.rate)
    _check_trajectory(loop, trajectory, config)
    settings = EngineSettings(contact_timeconst=config.contact_timeconst, contact_dampratio=config.contact_dampratio)
    kp, kd = (0.0, 0.0) if config.controller == "io" else (config.kp, config.kd)   # io: the torques alone
    engine = build_mujoco_robot(loop.robot, tuple(trajectory.actuators), kp, kd, settings,
                                _link_scale(config.scale_link))
    if config.video is not None:
        check_video_target(config.video)
        check_rendering(engine)
    x0 = start_state(spec, loop)
    replay = ReplaySettings(config.steps, kp, kd, config.controller, config.slip_limit)
    t0 = time.perf_counter()
    record = Replay(engine, loop, trajectory, replay,
                    on_step=lambda k, t: log.info(f"validate: step {k}/{config.steps} at t = {t:.3f} s")).run(x0)
    seconds = time.perf_counter() - t0
    reference, label = _reference(config, loop, x0)
    limits = loop.robot.torque_limits(tuple(trajectory.actuators))
    log.info(f"validate: hzd walking each step from the engine's states at its strike (+{1e3 * SETTLE:g} ms)")
    summary = summarize(loop.robot, record, reference, limits, config.steps, config.stride_tolerance,
                        attribute_steps(loop, record))
    result = ValidateResult(spec, loop, record, summary, label, config, settings, seconds)
    if config.video is not None:
        write_video(config.video, render_frames(engine, record.t, record.q, VIDEO_FPS), VIDEO_FPS)
    path = config.output or Path("out") / f"{Path(config.source).stem}.validation.h5"
    result.write(path)
    result.artifact = path
    return result


def _check(config: ValidateConfig) -> None:
    if config.steps < 1:
        raise ConfigError("must be at least 1", key="steps")
    for key in ("kp", "kd", "rate", "slip_limit", "stride_tolerance"):
        if not getattr(config, key) > 0:
            raise ConfigError("must be positive", key=key.replace("_", "-"))
    if not config.contact_timeconst >= 2.0 * EngineSettings.timestep:
        raise ConfigError(f"must be at least two physics steps ({2.0 * EngineSettings.timestep:g} s); MuJoCo "
                          "would clamp it", key="contact-timeconst")


def _inputs(config: ValidateConfig) -> tuple[GaitSpec, JointTrajectory | None]:
    """The gait and, if the source is one, the trajectory to replay."""
    source = Path(config.source)
    if source.suffix in (".h5", ".hdf5") and artifact_kind(source) == "trajectory":
        with read_artifact(source, "trajectory") as h5:
            spec = GaitSpec.from_dict(yaml.safe_load(str(h5.attrs["gait_yaml"])), source)
        return (load_gait(config.gait) if config.gait else spec), read_trajectory(source)
    if source.suffix == ".csv" or (source.suffix in (".yaml", ".yml") and _is_trajectory_yaml(source)):
        if config.gait is None:
            raise ConfigError(f"'{source}' is a trajectory without its gait; name the gait with --gait", key="gait")
        return load_gait(config.gait), read_trajectory(source)
    if config.gait is not None:
        raise ConfigError("--gait is for a trajectory source; the source is a gait already", key="gait")
    return load_gait(source), None


def _is_trajectory_yaml(path: Path) -> bool:
    data = parse_yaml(read_text(path, "YAML file"), path)
    return isinstance(data, dict) and "samples" in data


def _export(loop: ClosedLoop, spec: GaitSpec, rate: float) -> JointTrajectory:
    """The gait's exported step, as hzd export-trajectory makes it (Zhao (43), (53))."""
    x_minus = start_state(spec, loop)
    if len(loop.system) == 1:
        return reconstruct_step(loop, x_minus, rate)
    return integrate_cycle(loop, x_minus, rate)


def _check_trajectory(loop: ClosedLoop, trajectory: JointTrajectory, config: ValidateConfig) -> None:
    domains = loop.system.domains
    same = (trajectory.coordinates == loop.robot.coordinates
            and all(list(d.actuators) == trajectory.actuators for d in domains)
            and (trajectory.domain_names == [d.name for d in domains] if len(domains) > 1
                 else len(trajectory.domain_names) <= 1))
    if not same:
        raise InputDataError("the trajectory was exported for other actuators, coordinates or domains than the gait's",
                             file=config.source, hint="export it from the same gait (hzd export-trajectory GAIT)")


def _link_scale(items: list[str]) -> dict[str, float]:
    scale = {}
    for item in items:
        link, _, value = item.partition("=")
        try:
            factor = float(value)
        except ValueError:
            raise ConfigError(f"'{item}' is not LINK=FACTOR", key="scale-link") from None
        if not link or not factor > 0:
            raise ConfigError(f"'{item}' is not LINK=FACTOR with a positive factor", key="scale-link")
        scale[link] = factor
    return scale


def _reference(config: ValidateConfig, loop: ClosedLoop, x0: np.ndarray) -> tuple[StepFigures, str]:
    """hzd's steps: from the --reference artifact, or simulated here from x0 (the gait's controller)."""
    if config.reference is None:
        return hzd_steps(loop, x0, config.steps), f"hzd simulate (its controller, eps = {loop.epsilon:g}), " \
                                                  f"{config.steps} steps"
    with read_artifact(config.reference, "simulate") as h5:
        groups = [h5["segments"][k] for k in sorted(h5["segments"])]
        ends = [(float(g["t"][-1]), g["q"][-1]) for g in groups if bool(g.attrs["relabels"])]
        start = h5["x0"][()][:loop.n]
    if not ends or len(start) != loop.n:
        raise InputDataError("the simulate artifact has no step of this robot", file=config.reference)
    times = np.array([0.0] + [t for t, _ in ends])
    return figures_of_strikes(loop.robot, times, np.vstack([start] + [q for _, q in ends])), \
        f"{config.reference} ({len(ends)} steps)"


def _write_validation(h5: h5py.File, result: ValidateResult) -> None:
    """The artifact's layout (docs/validation.md)."""
    record, summary = result.record, result.summary_
    h5.attrs.update({"engine": "mujoco", "engine_version": mujoco_module().__version__,
                     "gait_yaml": yaml.safe_dump(result.spec.to_dict(), sort_keys=False),
                     "summary_yaml": yaml.safe_dump(summary.to_dict(), sort_keys=False),
                     "engine_settings_yaml": yaml.safe_dump(dict(result.settings.__dict__), sort_keys=False),
                     "reference": result.reference, "outcome": record.outcome, "reason": record.reason,
                     "passed": summary.passed})
    for key in ("t", "q", "v", "step", "tau", "domain", "error", "torque", "feedforward", "normal_force", "depth",
                "slip", "position", "velocity", "closure"):
        h5.create_dataset(f"samples/{key}", data=getattr(record, key), compression="gzip")
    for key, values in (("coordinates", result.loop.robot.coordinates), ("actuators", record.actuators),
                        ("contact_roles", record.roles)):
        h5.create_dataset(key, data=list(values), dtype=h5py.string_dtype())
    h5.create_dataset("strikes/t", data=[s.time for s in record.strikes])
    h5.create_dataset("strikes/q", data=np.array([s.q for s in record.strikes]).reshape(-1, result.loop.n))
    for key, values in summary.table.columns().items():
        h5.create_dataset(f"steps/{key}", data=values)
