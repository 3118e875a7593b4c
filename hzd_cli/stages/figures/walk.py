"""A ``simulate`` artifact read for the figures: samples per domain segment, with what the
robot model adds to them (point positions, joint angles and rates, the velocity-modulating
output, normal contact forces).

Phase-portrait coordinates are Ames's (theta_sf, theta_sk, theta_hip, theta_nsk), outputs
evaluated on the robot, for a point-foot robot without a base pitch (the kneed biped);
otherwise the robot's own coordinates: base pitch and joints.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from hzd_cli.io.artifact import read_artifact
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot

#: Ames's configuration coordinates of the kneed biped (Fig. 1 (a)), as outputs.
AMES_COORDINATES = ("theta_sf", "theta_sk", "theta_hip", "theta_nsk")


@dataclass
class SegmentSamples:
    """One domain's flow (N samples), as the figures use it.

    Attributes:
        step: Step index.
        domain: Domain name.
        t: Simulation time (N,) [s].
        actual: Actual position outputs (N, p); ``desired`` = actual - y2.
        velocity: The velocity-modulating output y_sa (N,) [m].
        angle: Phase-portrait coordinates (N, k) [rad]; ``rate`` their rates [rad/s].
        torque: Actuator name -> input (N,) [N m].
        normal: Contact role -> normal force (N,) [N].
        points: Point role -> world (x, z) (N, 2) [m].
    """

    step: int
    domain: str
    t: np.ndarray
    actual: np.ndarray
    desired: np.ndarray
    velocity: np.ndarray
    angle: np.ndarray
    rate: np.ndarray
    torque: dict[str, np.ndarray] = field(default_factory=dict)
    normal: dict[str, np.ndarray] = field(default_factory=dict)
    points: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class Walk:
    """A simulated walk: the gait, its robot and the samples of every segment."""

    spec: GaitSpec
    robot: Robot
    outputs: tuple[str, ...]
    coordinates: tuple[str, ...]
    segments: list[SegmentSamples]

    @property
    def steps(self) -> list[int]:
        return sorted({s.step for s in self.segments})

    def of_step(self, step: int) -> list[SegmentSamples]:
        return [s for s in self.segments if s.step == step]

    @property
    def coordinate_labels(self) -> list[str]:
        """Phase-portrait coordinates in the stance/swing labelling."""
        return [coordinate_label(self.robot, c) for c in self.coordinates]

    @property
    def names(self) -> list[str]:
        """All outputs: the velocity-modulating one first, then the position outputs."""
        return [self.spec.gait.velocity_output, *self.outputs]

    def limits(self) -> dict[str, float]:
        """Torque bound of each actuator [N m]."""
        return {name: a.limit for name, a in self.robot.actuators.items()}

    def time(self, step: int) -> np.ndarray:
        """Time from the step's start (N,) [s] over the step's segments."""
        segs = self.of_step(step)
        return np.concatenate([s.t for s in segs]) - segs[0].t[0]

    def run(self, step: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(t, actual, desired) of one step in the columns of :attr:`names`; the velocity-modulating
        output relative to its value at the step's start, desired v_hip t (Ames (13))."""
        segs, t = self.of_step(step), self.time(step)
        velocity = np.concatenate([s.velocity for s in segs])
        actual = np.column_stack([velocity - velocity[0], np.concatenate([s.actual for s in segs])])
        desired = np.column_stack([self.spec.gait.v_hip * t, np.concatenate([s.desired for s in segs])])
        return t, actual, desired

    def channels(self, step: int, key: str) -> dict[str, np.ndarray]:
        """Torques (``torque``) or normal forces (``normal``) over a step, NaN where a domain lacks one."""
        segs = self.of_step(step)
        names = list(dict.fromkeys(n for s in segs for n in getattr(s, key)))
        return {n: np.concatenate([getattr(s, key).get(n, np.full(s.t.size, np.nan)) for s in segs]) for n in names}

    def domain_starts(self, step: int) -> list[tuple[float, str]]:
        """(time from the step's start [s], domain name) of each segment of a step."""
        segs = self.of_step(step)
        return [(float(s.t[0] - segs[0].t[0]), s.domain) for s in segs]

    def frames(self, count: int, step: int | None = None) -> tuple[np.ndarray, dict[str, np.ndarray], np.ndarray]:
        """``count`` snapshots evenly spread in time over one step (or all steps).

        Returns:
            Times (F,) [s] (from the step's start for one step), point role -> (F, 2) world
            positions [m], and the step of each snapshot (F,).
        """
        segs = self.segments if step is None else self.of_step(step)
        t = np.concatenate([s.t for s in segs])
        pick = np.unique(np.searchsorted(t, np.linspace(t[0], t[-1], count)).clip(0, t.size - 1))
        points = {r: np.concatenate([s.points[r] for s in segs])[pick] for r in segs[0].points}
        steps = np.concatenate([np.full(s.t.size, s.step) for s in segs])[pick]
        return t[pick] - (t[0] if step is not None else 0.0), points, steps


def phase_coordinates(robot: Robot) -> tuple[str, ...]:
    """Names of the phase-portrait coordinates of a robot (see the module docstring): outputs,
    or coordinates of q (base pitch, joints)."""
    desc = robot.description
    legs = {"stance_shank", "stance_thigh", "swing_thigh", "swing_shank"}
    if not desc.feet and "pitch" not in desc.base and legs <= set(desc.segments):
        return AMES_COORDINATES
    first = len(desc.base) - (1 if "pitch" in desc.base else 0)
    return tuple(robot.coordinates[first:])


def coordinate_label(robot: Robot, name: str) -> str:
    """A coordinate's name in the stance/swing labelling: left_knee -> stance_knee (sides: stance: left)."""
    for role, side in robot.description.sides.items():
        if name.startswith(f"{side}_"):
            return f"{role}_{name[len(side) + 1:]}"
    return name


def read_walk(path: Path) -> Walk:
    """Read a ``simulate`` artifact and evaluate the robot model at its samples."""
    with read_artifact(path, "simulate") as h5:
        spec = GaitSpec.from_dict(yaml.safe_load(str(h5.attrs["gait_yaml"])), path)
        robot = spec.robot.build()
        cycle = robot.description.hybrid[spec.actuation]
        names = tuple(spec.gait.outputs)
        coordinates = phase_coordinates(robot)
        segments = [_segment(robot, cycle[int(g.attrs["domain"])], g, spec.gait, coordinates)
                    for _, g in sorted(h5["segments"].items())]
    return Walk(spec, robot, names, coordinates, segments)


def _segment(robot: Robot, domain, g, gait, coordinates: tuple[str, ...]) -> SegmentSamples:
    q, v = g["q"][()], g["v"][()]
    kins = [RobotKinematics(robot, qi, vi) for qi, vi in zip(q, v)]
    velocity_output = gait.velocity_output
    if domain.outputs is None or tuple(domain.outputs) == tuple(gait.outputs):
        actual, desired = g["actual"][()], g["actual"][()] - g["y2"][()]
    else:       # a domain controlling some of the outputs (Zhao (30)): all of them, from the model
        actual = np.array([[output(n)(k).value for n in gait.outputs] for k in kins])
        desired = np.array([[gait.desired(n, tau)[0] for n in gait.outputs] for tau in g["tau"][()]])
    if coordinates == AMES_COORDINATES:
        jets = [[output(c)(k) for c in coordinates] for k in kins]
        angle = np.array([[j.value for j in row] for row in jets])
        rate = np.array([[j.rate for j in row] for row in jets])
    else:
        idx = [robot.coordinate_index(c) for c in coordinates]
        angle, rate = q[:, idx], v[:, idx]
    u = g["u"][()]
    return SegmentSamples(
        step=int(g.attrs["step"]), domain=str(g.attrs["domain_name"]), t=g["t"][()], actual=actual,
        desired=desired, velocity=np.array([output(velocity_output)(k).value for k in kins]),
        angle=angle, rate=rate, torque={name: u[:, i] for i, name in enumerate(domain.actuators)},
        normal=_normal_forces(robot, domain.contacts, g["wrench"][()]),
        points={role: np.array([[k.point(role)[0].value, k.point(role)[1].value] for k in kins])
                for role in robot.description.points})


def _normal_forces(robot: Robot, contacts: tuple[str, ...], wrench: np.ndarray) -> dict[str, np.ndarray]:
    """Normal force of each held contact from the stacked wrench (closures first, then contacts)."""
    forces, start = {}, len(robot.description.closures)
    for role in contacts:
        components = CONTACT_TYPES[robot.description.contacts[role].type]
        forces[role] = wrench[:, start + components.index("z")]
        start += len(components)
    return forces
