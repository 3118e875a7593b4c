"""Stage ``export-trajectory``: desired joint trajectories of a gait, Zhao Sect. VI (43), (53).

Reconstructs the desired positions, velocities and feed-forward torques over one step from
the gait's fixed point (see :mod:`hzd_cli.model.zero_dynamics.reconstruction`), keyed by the URDF's
joint names with the phase variable tau, and writes them as the ``trajectory`` artifact
and, on request, as CSV or YAML (formats in :mod:`hzd_cli.io.trajectory_file`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ConfigError
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, closed_loop_of, load_gait, start_state
from hzd_cli.io.trajectory_file import write_csv, write_yaml
from hzd_cli.model.control.joint_trajectory import JointTrajectory
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.reconstruction import integrate_cycle, reconstruct_step
from hzd_cli.stages.export_config import ExportConfig


@dataclass
class ExportResult:
    """An exported trajectory and the files written."""

    spec: GaitSpec
    trajectory: JointTrajectory
    relabel: list[list[str]]
    max_output_error: float
    files: dict[str, Path]
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        t = self.trajectory
        return {"stage": "export-trajectory", "gait": str(self.spec.source), "samples": len(t.t),
                "step_time": t.step_time, "method": t.method, "coordinates": t.coordinates, "actuators": t.actuators,
                "max_output_error": self.max_output_error, "files": {k: str(v) for k, v in self.files.items()}}

    def report(self) -> str:
        t = self.trajectory
        lines = [f"{len(t.t)} samples over a {t.step_time:.4f} s step ({t.method}); joints: "
                 f"{', '.join(c for c in t.coordinates if not c.startswith('base_'))}",
                 (f"outputs reproduced to {self.max_output_error:.1e} at the samples" if t.domain is None else
                  f"domains {', '.join(t.domain_names)}; outputs within {self.max_output_error:.1e} of their desired "
                  "values at the samples (the closed loop's transients after the impacts)"),
                 "next step: swap " + ", ".join(" <-> ".join(pair) for pair in self.relabel)]
        return "\n".join(lines + [f"{k}: {v}" for k, v in self.files.items()])


def output_error(loop, traj: JointTrajectory) -> float:
    """Largest |y_a2(q_k) - y_d2(tau_k)| (of the outputs the sample's domain controls) and
    |tau(q_k) - tau_k| over the samples."""
    worst = 0.0
    domains = traj.domain if traj.domain is not None else np.zeros(len(traj.t), dtype=int)
    for q, tau, i in zip(traj.q, traj.tau, domains):
        kin = RobotKinematics(loop.robot, q, np.zeros(loop.robot.nv))
        tau_q = (output(loop.gait.velocity_output)(kin).value - loop.gait.tau_offset) / loop.gait.v_hip
        worst = max(worst, abs(tau_q - tau))
        for name in loop.gait.outputs_of(int(i)):
            worst = max(worst, abs(output(name)(kin).value - loop.gait.desired(name, float(tau))[0]))
    return float(worst)


def run_export(config: ExportConfig) -> ExportResult:
    """The ``export-trajectory`` stage."""
    if not config.rate > 0:
        raise ConfigError("must be positive", key="rate")
    if config.format != "h5" and config.output is not None and config.output.suffix == ".h5":
        raise ConfigError(f"a {config.format} file must not end in .h5: the artifact is written beside it as "
                          f"{config.output.with_suffix('.h5')}", key="output")
    spec = load_gait(config.gait)
    loop = closed_loop_of(spec)
    if len({tuple(d.actuators) for d in loop.system.domains}) > 1:
        raise ConfigError(f"the domains of cycle '{spec.actuation}' use different actuators; a trajectory has one "
                          "torque column per actuator", key="gait", file=config.gait)
    x_minus = start_state(spec, loop)
    traj = reconstruct_step(loop, x_minus, config.rate) if len(loop.system) == 1 else integrate_cycle(
        loop, x_minus, config.rate)
    relabel = [list(pair) for pair in loop.robot.description.relabel_swap]
    target = config.output or Path("out") / f"{Path(config.gait).stem}.trajectory.{config.format}"
    artifact = target if config.format == "h5" else target.with_suffix(".h5")
    error = output_error(loop, traj)
    with write_artifact(artifact, "trajectory", config=as_dict(config), inputs={"gait": config.gait}) as h5:
        for key in ("t", "tau", "q", "v", "u"):
            h5.create_dataset(key, data=getattr(traj, key))
        h5.create_dataset("coordinates", data=traj.coordinates, dtype=h5py.string_dtype())
        h5.create_dataset("actuators", data=traj.actuators, dtype=h5py.string_dtype())
        if traj.domain is not None:
            h5.create_dataset("domain", data=traj.domain)
            h5.create_dataset("domain_names", data=traj.domain_names, dtype=h5py.string_dtype())
        h5.attrs.update({"step_time": traj.step_time, "rate": config.rate, "method": traj.method,
                         "relabel_yaml": yaml.safe_dump(relabel), "max_output_error": error,
                         "gait_yaml": yaml.safe_dump(spec.to_dict(), sort_keys=False)})
    files = {"artifact": artifact}
    if config.format == "csv":
        write_csv(target, traj)
        files["csv"] = target
    elif config.format == "yaml":
        write_yaml(target, traj, config.rate, relabel)
        files["yaml"] = target
    return ExportResult(spec, traj, relabel, error, files, artifact)
