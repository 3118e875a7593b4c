"""A planar biped: Pinocchio model from URDF plus the robot YAML.

Coordinates: q = (planar base coordinates, joint angles) with nq = nv; the base is a
composite Pinocchio joint (PX, PZ[, revolute about -y]) on the URDF's root link, so that
the base pitch, like every pitch here, is counter-clockwise positive seen with x
forward to the right and z up. Out-of-plane joints listed under ``lock`` are locked at
zero with ``pinocchio.buildReducedModel``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.errors import RobotModelError
from hzd_cli.model.outputs.definitions import declare_robot_outputs
from hzd_cli.model.robot.description import RobotDescription

BASE_NAMES = {"x": "base_x", "z": "base_z", "pitch": "base_pitch"}


@dataclass(frozen=True)
class Actuator:
    """A resolved actuator: its column of B (nv,) and torque limit [N m]."""

    name: str
    column: np.ndarray
    limit: float


class Robot:
    """A planar biped ready for dynamics.

    Attributes:
        description: The parsed robot YAML.
        model: Pinocchio model (nq = nv).
        urdf_text: The URDF it was built from.
        coordinates: Names of the coordinates, shape (nq,).
        point_frames: Point role -> Pinocchio frame id.
        actuators: Name -> :class:`Actuator`.
        relabel: Signed permutation matrix R (nq, nq) with q+ = R q at a relabelling impact.
        lengths: Length role -> length [m] at the neutral configuration.
    """

    def __init__(self, description: RobotDescription, urdf_text: str) -> None:
        self.description = description
        self.urdf_text = urdf_text
        self.name = description.name
        self.model = _build_model(description, urdf_text)
        self.data = self.model.createData()
        self.dynamics_data = self.model.createData()  # for CRBA/RNEA, so kinematics data stays valid
        self.nq, self.nv = self.model.nq, self.model.nv
        self.coordinates = _coordinate_names(self.model, description)
        self.point_frames = {role: self._frame(role, frame) for role, frame in description.points.items()}
        self.relabel = _relabel_matrix(self, description)
        self.neutral = np.zeros(self.nq)
        self.angular = _angular_coordinates(self.model, description)
        self.lengths = {k: self._distance(*pair) for k, pair in description.lengths.items()}
        self.actuators = {k: self._actuator(k) for k in description.actuators}
        self.closure_matrix = self._closures()
        self._springs = [(self.coordinate_index(sp.joints[0], f"springs.{sp.name}"),
                          self.coordinate_index(sp.joints[1], f"springs.{sp.name}"), sp.stiffness, sp.damping)
                         for sp in description.springs]
        self.total_mass = float(sum(inertia.mass for inertia in self.model.inertias))
        for name, coefficients in description.outputs.items():
            for joint in coefficients:
                self.coordinate_index(joint, f"outputs.{name}")
        declare_robot_outputs(description.outputs)

    # -- construction helpers -------------------------------------------------
    def _frame(self, role: str, frame: str) -> int:
        if not self.model.existFrame(frame):
            raise RobotModelError(f"point '{role}' names frame '{frame}', which the URDF does not have",
                                  file=self.description.path, name=frame,
                                  hint=f"frames of the model: {', '.join(f.name for f in self.model.frames)}")
        return self.model.getFrameId(frame)

    def _distance(self, a: str, b: str) -> float:
        pin.framesForwardKinematics(self.model, self.data, self.neutral)
        pa = self.data.oMf[self.point_frames[a]].translation
        pb = self.data.oMf[self.point_frames[b]].translation
        return float(np.linalg.norm((pa - pb)[[0, 2]]))  # in the sagittal plane

    def _actuator(self, name: str) -> Actuator:
        spec = self.description.actuators[name]
        if spec.joint is not None:
            column = np.zeros(self.nv)
            column[self.coordinate_index(spec.joint, key=f"actuators.{name}")] = 1.0
            return Actuator(name, column, spec.limit)
        from hzd_cli.model.robot.kinematics import (
            RobotKinematics,  # kinematics needs a built robot
        )
        kin = RobotKinematics(self, self.neutral, np.zeros(self.nv))
        first, second = spec.relative
        row = kin.pitch(first).J - (kin.pitch(second).J if second != "world" else 0.0)
        return Actuator(name, np.asarray(row, dtype=float), spec.limit)

    def _closures(self) -> np.ndarray:
        C = np.zeros((len(self.description.closures), self.nv))
        for i, closure in enumerate(self.description.closures):
            for name, c in closure.coefficients.items():
                C[i, self.coordinate_index(name, f"closures.{closure.name}")] = c
        return C

    # -- queries --------------------------------------------------------------
    def passive_forces(self, q: np.ndarray, v: np.ndarray) -> np.ndarray | None:
        """Generalized forces of the springs and dampers (nv,), or None without springs."""
        if not self._springs:
            return None
        tau = np.zeros(self.nv)
        for a, b, k, d in self._springs:
            t = k * (q[a] - q[b]) + d * (v[a] - v[b])
            tau[a] -= t
            tau[b] += t
        return tau

    def spring_energy(self, q: np.ndarray) -> float:
        """Elastic energy of the springs [J]."""
        return float(sum(0.5 * k * (q[a] - q[b]) ** 2 for a, b, k, _ in self._springs))

    def spring_dissipation(self, v: np.ndarray) -> float:
        """Power dissipated by the springs' dampers [W]: sum of D (v_A - v_B)^2."""
        return float(sum(d * (v[a] - v[b]) ** 2 for a, b, _, d in self._springs))

    def coordinate_index(self, name: str, key: str | None = None) -> int:
        """Index in q of a coordinate (a URDF joint name or ``base_x``/``base_z``/``base_pitch``)."""
        if name not in self.coordinates:
            raise RobotModelError(f"'{key or name}' names joint '{name}', which the model does not have",
                                  file=self.description.path,
                                  name=key or name, hint=f"coordinates: {', '.join(self.coordinates)}")
        return self.coordinates.index(name)

    def output_coefficients(self, name: str) -> np.ndarray:
        """c (nv,) of a robot-declared linear output y = sum_j c_j q_j (Zhao (25)).

        Raises:
            KeyError: the robot declares no such output.
        """
        coefficients = self.description.outputs.get(name)
        if coefficients is None:
            raise KeyError(f"robot '{self.name}' declares no output '{name}'")
        c = np.zeros(self.nv)
        for joint, weight in coefficients.items():
            c[self.coordinate_index(joint, f"outputs.{name}")] += weight
        return c

    def actuation_matrix(self, names: tuple[str, ...]) -> np.ndarray:
        """B (nv, m) of the named actuators: generalized force = B u (principle of virtual work)."""
        return np.stack([self.actuators[n].column for n in names], axis=1)

    def torque_limits(self, names: tuple[str, ...]) -> np.ndarray:
        return np.array([self.actuators[n].limit for n in names])

    def wrap(self, q: np.ndarray) -> np.ndarray:
        """q with every angle (base pitch, revolute joints) wrapped into (-pi, pi]."""
        q = q.copy()
        q[self.angular] = np.pi - np.mod(np.pi - q[self.angular], 2.0 * np.pi)
        return q

    def configuration(self, values: dict[str, float]) -> np.ndarray:
        """q from coordinate name -> value (others zero)."""
        q = np.zeros(self.nq)
        for name, value in values.items():
            q[self.coordinate_index(name)] = value
        return q

    def point_position(self, q: np.ndarray, role: str) -> np.ndarray:
        """World (x, z) of a point role at configuration q, [m]."""
        pin.framesForwardKinematics(self.model, self.data, q)
        return self.data.oMf[self.point_frames[role]].translation[[0, 2]].copy()

    def mechanical_energy(self, q: np.ndarray, v: np.ndarray) -> float:
        """Kinetic plus potential energy [J] (gravity along -z)."""
        kinetic = pin.computeKineticEnergy(self.model, self.data, q, v)
        return float(kinetic + pin.computePotentialEnergy(self.model, self.data, q))


def _build_model(description: RobotDescription, urdf_text: str) -> pin.Model:
    root = pin.JointModelComposite()
    for b in description.base:
        if b == "x":
            root.addJoint(pin.JointModelPX())
        elif b == "z":
            root.addJoint(pin.JointModelPZ())
        else:
            root.addJoint(pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0])))
    try:
        model = pin.buildModelFromXML(urdf_text, root) if description.base else pin.buildModelFromXML(urdf_text)
    except (RuntimeError, ValueError) as error:
        raise RobotModelError(f"Pinocchio cannot read the URDF ({error})", file=description.path) from error
    if description.lock:
        ids = []
        for name in description.lock:
            if not model.existJointName(name):
                raise RobotModelError(f"'lock' names joint '{name}', which the URDF does not have",
                                      file=description.path, name=name)
            ids.append(model.getJointId(name))
        model = pin.buildReducedModel(model, ids, pin.neutral(model))
    for j in range(2 if description.base else 1, model.njoints):
        if model.joints[j].nq != 1 or model.joints[j].nv != 1:
            raise RobotModelError(f"joint '{model.names[j]}' has {model.joints[j].nq} coordinates; a planar model "
                                  "needs one-degree-of-freedom joints", file=description.path, name=model.names[j],
                                  hint="lock out-of-plane joints under 'lock'; use 'revolute' instead of 'continuous'")
    return model


def _coordinate_names(model: pin.Model, description: RobotDescription) -> list[str]:
    names = [BASE_NAMES[b] for b in description.base]
    names += [model.names[j] for j in range(2 if description.base else 1, model.njoints)]
    return names


def _angular_coordinates(model: pin.Model, description: RobotDescription) -> np.ndarray:
    """Mask (nq,) of the coordinates that are angles (base pitch and revolute joints)."""
    mask = [b == "pitch" for b in description.base]
    for j in range(2 if description.base else 1, model.njoints):
        mask.append("R" in model.joints[j].shortname().replace("JointModel", "")[:2])
    return np.array(mask, dtype=bool)


def _relabel_matrix(robot: Robot, description: RobotDescription) -> np.ndarray:
    """Signed permutation R from the YAML's swap pairs and negated coordinates."""
    R = np.eye(robot.nq)
    seen: dict[str, str] = {}
    for a, b in description.relabel_swap:
        for name in (a, b):
            if name in seen:
                raise RobotModelError(f"relabel is not a permutation with signs: '{name}' appears in two swaps",
                                      file=description.path, name="relabel.swap")
            seen[name] = "swap"
        i, j = robot.coordinate_index(a, "relabel.swap"), robot.coordinate_index(b, "relabel.swap")
        if i == j:
            raise RobotModelError(f"relabel swaps '{a}' with itself", file=description.path, name="relabel.swap")
        R[[i, j]] = R[[j, i]]
    for name in description.relabel_negate:
        if seen.get(name) == "negate":
            raise RobotModelError(f"relabel negates '{name}' twice", file=description.path, name="relabel.negate")
        seen[name] = "negate"
        R[robot.coordinate_index(name, "relabel.negate")] *= -1.0
    if not np.array_equal(R @ R, np.eye(robot.nq)):
        raise RobotModelError("relabel applied twice is not the identity (negate both or neither coordinate of a "
                              "swapped pair)", file=description.path, name="relabel")
    return R
