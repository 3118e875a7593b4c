"""Stage ``robot``: build a robot's URDF and YAML (``hzd robot build``) or describe one (``hzd robot show``).

``build`` generates the kneed biped of a subject (or a published parameter set) as files a
user can pass to ``--robot`` or open in other tools: ``<name>.urdf``, ``<name>.yaml`` beside
it (the shipped robot YAML pointing at that URDF) and a ``robot`` artifact with the
parameters. ``show`` loads any robot and lists its coordinates, points, actuators, mass,
segment lengths and domain cycles with their actuation types (Zhao's counting).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import yaml

from hzd_cli.errors import ConfigError
from hzd_cli.io.artifact import write_artifact, write_text_atomic
from hzd_cli.io.config import as_dict
from hzd_cli.io.robot_library import RobotChoice, robot_yaml_path
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.robot.robot import Robot
from hzd_cli.stages.robot_build_config import RobotBuildConfig, RobotShowConfig


@dataclass
class RobotInfo:
    """Description of a built or shown robot."""

    robot: Robot
    files: dict[str, Path]

    def summary(self) -> dict[str, Any]:
        r = self.robot
        cycles = {name: [{"domain": d.name, "contacts": list(d.contacts), "actuators": list(d.actuators),
                          "actuation": d.actuation} for d in HybridSystem(r, name).domains]
                  for name in r.description.hybrid}
        return {"stage": "robot", "name": r.name, "coordinates": r.coordinates, "mass": r.total_mass,
                "lengths": r.lengths, "points": r.description.points,
                "actuators": {k: a.limit for k, a in r.actuators.items()}, "cycles": cycles,
                "files": {k: str(v) for k, v in self.files.items()}}

    def report(self) -> str:
        s = self.summary()
        lines = [f"{s['name']}: {len(s['coordinates'])} coordinates ({', '.join(s['coordinates'])}), "
                 f"mass {s['mass']:.3f} kg, lengths " + ", ".join(f"{k} {v:.4f} m" for k, v in s["lengths"].items())]
        for name, domains in s["cycles"].items():
            lines.append(f"cycle '{name}': " + " -> ".join(f"{d['domain']} [{', '.join(d['contacts'])}; "
                                                           f"{d['actuation']}]" for d in domains))
        lines += [f"{role}: {path}" for role, path in s["files"].items()]
        return "\n".join(lines)


def run_robot_build(config: RobotBuildConfig) -> RobotInfo:
    """Write the kneed biped of a subject (or a published set) as URDF + YAML + artifact."""
    if (config.subject is None) == (config.params is None):
        raise ConfigError("give exactly one of --subject and --params", key="subject")
    choice = RobotChoice.resolve("kneed_biped", config.subject, config.params, config.placement)
    robot = choice.build()
    name = f"kneed_biped_{choice.kneed.name}"
    out = Path(config.output)
    out.mkdir(parents=True, exist_ok=True)
    urdf, desc = out / f"{name}.urdf", out / f"{name}.yaml"
    raw = yaml.safe_load(robot_yaml_path("kneed_biped").read_text())
    raw["urdf"] = {"file": urdf.name}
    raw["description"] = f"{raw.get('description', '')} Parameters: {choice.kneed.source}"
    artifact = out / f"{name}.robot.h5"
    inputs = {"subject": config.subject} if config.subject else {}
    with write_artifact(artifact, "robot", config=as_dict(config), inputs=inputs) as h5:
        h5.attrs["urdf"] = robot.urdf_text
        h5.attrs["parameters_yaml"] = yaml.safe_dump(asdict(choice.kneed), sort_keys=False)
    write_text_atomic(urdf, robot.urdf_text)
    write_text_atomic(desc, yaml.safe_dump(raw, sort_keys=False))
    return RobotInfo(robot, {"urdf": urdf, "yaml": desc, "artifact": artifact})


def run_robot_show(config: RobotShowConfig) -> RobotInfo:
    """Load a robot and describe it."""
    choice = RobotChoice.resolve(config.robot, config.subject, config.params, config.placement)
    return RobotInfo(choice.build(), {"yaml": robot_yaml_path(config.robot)})
