"""Gait files: what ``hzd simulate``, ``hzd stability`` and ``hzd export-trajectory`` take.

A gait is either the artifact of ``hzd optimize`` or a YAML file written by hand, so
that published or edited parameters can be simulated and analysed (Ames Sect. 4 does
this with Table 1's parameters and one alpha_5 changed). YAML keys:

=================  ===========================================================
robot              shipped name, robot YAML or URDF (default ``kneed_biped``)
subject            subject file: anthropometrics of a generated robot and the
                   human data the outputs are compared with (optional)
params             published kneed-biped parameter set instead (``ames_s1``...)
placement          kneed-biped mass placement, ``ames`` or ``winter``
actuation          domain cycle of the robot (``full``, ``under``, ...)
epsilon            controller gain eps [1/s]
y1_gain            gain of the relative degree one row [1/s] (default 2 eps)
velocity_output    ``p_hip`` or ``p_hip_lin``
v_hip              desired hip velocity [m/s]
outputs            name -> {function: cwf|ecwf, params: [a1, ...]}
initial_state      {q: [...], v: [...]}: a state on the guard (optional; default:
                   the PHZD point (vartheta, vartheta_dot) of Ames (23)-(26))
tau_offset         y_sa(theta+) of Ames (15) [m] (optional; default: its value at
                   R vartheta(alpha), the post-impact configuration of the PHZD point)
=================  ===========================================================
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.errors import ConfigError, HzdError, InputDataError
from hzd_cli.io.artifact import read_artifact
from hzd_cli.io.config import load_yaml
from hzd_cli.io.option_ranges import range_of
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import RobotChoice, robot_yaml_path
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import declare_robot_outputs
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints

GAIT_KEYS = {"robot", "subject", "params", "placement", "actuation", "epsilon", "y1_gain", "velocity_output", "v_hip",
             "outputs", "initial_state", "tau_offset"}


@dataclass
class GaitSpec:
    """A gait with everything needed to rebuild its closed loop.

    Attributes:
        robot: The robot (with generated parameters resolved).
        actuation: Name of the robot's domain cycle.
        gait: Walking-function parameters.
        epsilon: Controller gain [1/s].
        y1_gain: Relative degree one gain [1/s] or None (2 eps).
        initial_state: A state on the last domain's guard (e.g. the fixed point), or None.
        subject: Subject file the gait was fitted to (for comparisons), or None.
        source: File the spec was read from.
    """

    robot: RobotChoice
    actuation: str
    gait: Gait
    epsilon: float
    y1_gain: float | None
    initial_state: np.ndarray | None
    subject: Path | None
    source: Path | None = None

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping; ``from_dict`` reads it back (the artifacts store it as YAML)."""
        data = {"robot_choice": self.robot.to_dict(), "actuation": self.actuation, "epsilon": self.epsilon,
                "y1_gain": self.y1_gain, "subject": str(self.subject) if self.subject else None, **self.gait.to_dict()}
        if self.initial_state is not None:
            data["initial_state"] = self.initial_state.tolist()
        return data

    def to_gait_yaml(self) -> dict[str, Any]:
        """The mapping of a gait YAML file (the keys above) that :func:`load_gait` reads back; for
        a generated robot only with the subject it is generated from."""
        if self.robot.kneed is not None and self.subject is None:
            raise ConfigError("a gait of a generated robot needs its subject to be written as YAML", key="subject")
        data: dict[str, Any] = {"robot": self.robot.robot, "actuation": self.actuation, "epsilon": self.epsilon}
        if self.subject is not None:
            data["subject"] = str(self.subject)
        if self.robot.kneed is not None:
            data["placement"] = self.robot.kneed.placement
        if self.y1_gain is not None:
            data["y1_gain"] = self.y1_gain
        data.update(self.gait.to_dict())
        if self.initial_state is not None:
            n = self.initial_state.size // 2
            data["initial_state"] = {"q": self.initial_state[:n].tolist(), "v": self.initial_state[n:].tolist()}
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: Path | None = None) -> "GaitSpec":
        robot = RobotChoice.from_dict(data["robot_choice"])
        gait = _gait(data, source or Path("<artifact>"), robot)
        state = data.get("initial_state")
        return cls(robot, str(data["actuation"]), gait, float(data["epsilon"]),
                   data.get("y1_gain"), None if state is None else np.asarray(state, dtype=float),
                   Path(data["subject"]) if data.get("subject") else None, source)


#: A gait file's numbers -> the option whose range they share (hzd_cli/io/option_ranges.py).
GAIT_NUMBER_OPTIONS = {"epsilon": "epsilon", "v_hip": "speed"}


def load_gait(path: Path | str) -> GaitSpec:
    """Read a gait from an ``optimize`` artifact or a gait YAML file."""
    p = Path(path)
    if p.suffix in (".h5", ".hdf5"):
        with read_artifact(p, ("optimize", "stability")) as h5:
            spec = GaitSpec.from_dict(yaml.safe_load(str(h5.attrs["gait_yaml"])), p)
        return spec
    return _gait_yaml(p)


def _gait_yaml(p: Path) -> GaitSpec:
    data = load_yaml(p)
    for key in data:
        if key not in GAIT_KEYS:
            raise ConfigError(f"unknown gait key; known keys: {', '.join(sorted(GAIT_KEYS))}", file=p, key=str(key))
    for key in ("epsilon", "v_hip"):
        if key not in data or isinstance(data[key], bool) or not isinstance(data[key], (int, float)):
            raise ConfigError("required number missing or not a number", file=p, key=key)
        allowed = range_of(GAIT_NUMBER_OPTIONS[key])
        if not allowed.contains(data[key]):
            raise ConfigError(f"{data[key]!r} is out of range: must be {allowed}", file=p, key=key)
    subject = Path(data["subject"]) if data.get("subject") else None
    try:
        robot = RobotChoice.resolve(str(data.get("robot", "kneed_biped")), subject, data.get("params"),
                                    str(data.get("placement", "ames")))
    except HzdError as error:
        raise ConfigError(str(error), file=p, key="robot") from error
    gait = _gait(data, p, robot)
    state = data.get("initial_state")
    x0 = None
    if state is not None:
        if not (isinstance(state, dict) and set(state) == {"q", "v"}):
            raise ConfigError("initial_state must be {q: [...], v: [...]}", file=p, key="initial_state")
        x0 = np.asarray(list(state["q"]) + list(state["v"]), dtype=float)
    y1 = data.get("y1_gain")
    return GaitSpec(robot, str(data.get("actuation", "full")), gait, float(data["epsilon"]),
                    None if y1 is None else float(y1), x0, subject, p)


def _gait(data: dict[str, Any], p: Path, robot: RobotChoice) -> Gait:
    """The gait's walking functions; its outputs may be built-in ones or the robot's declared ones."""
    declare_robot_outputs(load_robot_description(robot_yaml_path(robot.robot)).outputs)
    outputs = data.get("outputs")
    if not isinstance(outputs, dict) or not outputs:
        raise ConfigError("a gait needs 'outputs': name -> {function, params}", file=p, key="outputs")
    functions, params = {}, {}
    for name, entry in outputs.items():
        if not isinstance(entry, dict) or set(entry) - {"function", "params"} or "params" not in entry:
            raise ConfigError("each output needs {function: cwf|ecwf, params: [...]}", file=p, key=f"outputs.{name}")
        functions[name] = str(entry.get("function", "cwf"))
        params[name] = np.asarray(entry["params"], dtype=float)
    offset = data.get("tau_offset")
    try:
        return Gait(str(data.get("velocity_output", "p_hip")), float(data["v_hip"]), tuple(outputs), functions, params,
                    tau_offset=None if offset is None else float(offset))
    except (KeyError, ValueError) as error:
        raise InputDataError(str(error.args[0]), file=p, column="outputs") from None


def closed_loop_of(spec: GaitSpec, epsilon: float | None = None) -> ClosedLoop:
    """The robot's hybrid system with the gait's controllers (eps overridable); a gait without
    a tau offset gets the one of its PHZD point (Ames (15) with theta+ = R vartheta(alpha))."""
    system = HybridSystem(spec.robot.build(), spec.actuation)
    gait = spec.gait
    if gait.tau_offset is None and len(system) == 1:
        gait = gait.with_tau_offset(PHZDConstraints(system).point(gait).tau_start)
    return ClosedLoop(system, gait, spec.epsilon if epsilon is None else epsilon, spec.y1_gain)


def start_state(spec: GaitSpec, loop: ClosedLoop) -> np.ndarray:
    """The gait's initial state on the guard: the stored one, else the PHZD point of (23)-(26)."""
    if spec.initial_state is not None:
        if spec.initial_state.shape != (2 * loop.robot.nq,):
            raise InputDataError(f"initial_state has {spec.initial_state.size} values, the robot's state "
                                 f"{2 * loop.robot.nq}", file=spec.source or "<gait>", column="initial_state")
        return spec.initial_state.copy()
    return PHZDConstraints(loop.system).point(loop.gait).x_minus
