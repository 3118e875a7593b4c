"""The robot's configuration-space kinematics as Hessian jets (value, gradient, Hessian).

Point coordinates come from Pinocchio on the chain-base model
(:mod:`hzd_cli.model.robot.derivative_model`): positions, LOCAL_WORLD_ALIGNED frame
Jacobians and their kinematic Hessians; segment pitches are atan2 jets of two points, as in
:class:`hzd_cli.model.robot.kinematics.RobotKinematics`, so outputs evaluate unchanged.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from hzd_cli.model.outputs.hessian_jet import HessianJet, atan2
from hzd_cli.model.robot.derivative_model import derivative_model, frame_hessian

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class HessianKinematics:
    """Kinematics of ``robot`` at configuration q (nq,) as Hessian jets (the outputs' Kinematics protocol)."""

    def __init__(self, robot, q: np.ndarray) -> None:
        self.robot = robot
        self.q = np.asarray(q, dtype=float)
        dm = derivative_model(robot)
        model, data = dm.model, dm.hessian_data
        pin.computeJointJacobians(model, data, self.q)
        pin.updateFramePlacements(model, data)
        pin.computeJointKinematicHessians(model, data, self.q)
        self._points: dict[str, tuple[HessianJet, HessianJet]] = {}
        for role, fid in dm.frames.items():
            pos = data.oMf[fid].translation
            J = pin.getFrameJacobian(model, data, fid, _LWA)
            H = frame_hessian(model, data, fid)
            self._points[role] = tuple(HessianJet(float(pos[r]), J[r].copy(), H[r].copy()) for r in (0, 2))

    def point(self, name: str) -> tuple[HessianJet, HessianJet]:
        """(x, z) jets of a point role, world frame [m]."""
        return self._points[name]

    def pitch(self, segment: str) -> HessianJet:
        """Pitch jet of a segment [rad]: legs from the downward vertical, feet from the horizontal."""
        desc = self.robot.description
        if segment in desc.segments:
            upper, lower = desc.segments[segment]
            (ux, uz), (lx, lz) = self.point(upper), self.point(lower)
            return atan2(lx - ux, uz - lz)
        if segment in desc.feet:
            heel, toe = desc.feet[segment]
            (hx, hz), (tx, tz) = self.point(heel), self.point(toe)
            return atan2(tz - hz, tx - hx)
        raise KeyError(f"robot '{self.robot.name}' defines no segment '{segment}'")

    def length(self, segment: str) -> float:
        return self.robot.lengths[segment]

    def joint_output(self, name: str) -> HessianJet:
        """A robot-declared linear output sum_j c_j q_j (Zhao (25)): zero Hessian."""
        coefficients = self.robot.description.outputs.get(name)
        if coefficients is None:
            raise KeyError(f"robot '{self.robot.name}' declares no output '{name}'")
        c = np.zeros(self.robot.nv)
        for joint, weight in coefficients.items():
            c[self.robot.coordinate_index(joint, f"outputs.{name}")] += weight
        return HessianJet(float(c @ self.q), c, np.zeros((self.robot.nv, self.robot.nv)))
