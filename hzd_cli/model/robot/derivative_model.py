"""The robot's Pinocchio model rebuilt for the analytical derivative algorithms.

:class:`~hzd_cli.model.robot.robot.Robot` mounts the URDF on one composite base joint
(PX, PZ[, revolute about -y]). Pinocchio's derivative algorithms
(``computeForwardKinematicsDerivatives``, ``computeRNEADerivatives``, the centroidal and
kinematic-Hessian ones) treat a joint's motion subspace as constant in the joint's own
frame; the composite's is not (its x and z axes turn with the pitch), and their
q-derivatives in the base coordinates come out wrong. The model here carries the same
coordinates q = (x, z[, pitch], joints) and the same bodies, with the base as a chain of
three one-degree-of-freedom joints joined by massless bodies: identical kinematics and
dynamics, and every derivative algorithm exact on it (tests/test_motion_kinematics.py
compares both models and every derivative with finite differences).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.errors import RobotModelError
from hzd_cli.model.robot.robot import BASE_NAMES


@dataclass(frozen=True)
class DerivativeModel:
    """The chain-base model of a robot and Pinocchio data for it.

    Attributes:
        model: Pinocchio model with coordinates in the robot's order (nq = nv).
        kinematics_data: Data for the point kinematics and their derivatives.
        dynamics_data: Data for RNEA and its derivatives.
        hessian_data: Data for the contact Jacobians and kinematic Hessians.
        com_data: Data for the centre of mass and the centroidal derivatives.
        frames: Point role -> frame id in ``model``.
        total_mass: Sum of the body masses [kg].
        anchors: Point role -> (frame id, parent joint, placement on it): read once, since a
            frame's lookup in ``model.frames`` costs more than its kinematics.
    """

    model: pin.Model
    kinematics_data: pin.Data
    dynamics_data: pin.Data
    hessian_data: pin.Data
    com_data: pin.Data
    frames: dict[str, int]
    total_mass: float
    anchors: dict[str, tuple[int, int, pin.SE3]]


_CACHE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def derivative_model(robot) -> DerivativeModel:
    """The :class:`DerivativeModel` of a robot (built once per robot and cached)."""
    found = _CACHE.get(robot)
    if found is None:
        model = chain_base_model(robot)
        frames = {role: model.getFrameId(robot.model.frames[fid].name) for role, fid in robot.point_frames.items()}
        anchors = {role: (fid, model.frames[fid].parentJoint, model.frames[fid].placement.copy())
                   for role, fid in frames.items()}
        found = DerivativeModel(model, model.createData(), model.createData(), model.createData(),
                                model.createData(), frames, float(sum(i.mass for i in model.inertias)), anchors)
        _CACHE[robot] = found
    return found


def chain_base_model(robot) -> pin.Model:
    """The robot's model with its base as a chain of 1-dof joints (PX, PZ, revolute about -y).

    The URDF is read with a fixed root, reduced like the robot's (``lock``) and appended to
    the base chain at the last base joint, so that the coordinates keep the robot's order.
    """
    description = robot.description
    fixed = pin.buildModelFromXML(robot.urdf_text)
    if description.lock:
        fixed = pin.buildReducedModel(fixed, [fixed.getJointId(n) for n in description.lock], pin.neutral(fixed))
    if not description.base:
        return fixed
    base = pin.Model()
    parent, frame = 0, 0
    for b in description.base:
        joint = {"x": pin.JointModelPX, "z": pin.JointModelPZ}.get(b)
        joint_model = joint() if joint else pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0]))
        parent = base.addJoint(parent, joint_model, pin.SE3.Identity(), BASE_NAMES[b])
        base.appendBodyToJoint(parent, pin.Inertia.Zero(), pin.SE3.Identity())
        frame = base.addJointFrame(parent)
    model = pin.appendModel(base, fixed, frame, pin.SE3.Identity())
    if model.nv != robot.nv or [model.names[j] for j in range(1, model.njoints)] != list(robot.coordinates):
        raise RobotModelError("the chain-base model for the derivatives does not reproduce the robot's coordinates",
                              file=description.path, name="base")
    return model


def frame_hessian(model: pin.Model, data: pin.Data, fid: int) -> np.ndarray:
    """H (6, nv, nv) with H[i, j, l] = dJ[i, j]/dq_l of the LOCAL_WORLD_ALIGNED frame Jacobian J.

    Needs computeJointJacobians and computeJointKinematicHessians first. The binding's array
    has C strides over a column-major buffer, so it is re-read in Fortran order.
    """
    H = np.asarray(pin.getFrameKinematicHessian(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED))
    return np.ascontiguousarray(H).reshape(-1).reshape(H.shape, order="F")
