"""The robot's kinematics at a state (q, v) as jets, for outputs, guards and contacts.

Pinocchio gives, for every frame, the world position, the linear Jacobian in the
LOCAL_WORLD_ALIGNED frame (so J v is the world velocity) and the classical acceleration
at zero joint acceleration, which is the drift J' v of the point's acceleration. Point
coordinates x and z become :class:`~hzd_cli.model.outputs.jet.Jet` objects; segment pitches are
atan2 jets of their two points, exactly as the human's pitches come from two markers.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from hzd_cli.model.outputs.jet import Jet, atan2
from hzd_cli.model.robot.segment_pitches import SegmentPitches

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
#: Rows of a frame Jacobian for a world component: 0 = x, 2 = z, 4 = pitch (about y).
COMPONENT_ROWS = {"x": 0, "z": 2, "pitch": 4}


class RobotKinematics(SegmentPitches):
    """Kinematics of ``robot`` at (q, v); implements the outputs' Kinematics protocol.

    Args:
        robot: The robot (:class:`hzd_cli.model.robot.robot.Robot`).
        q: Configuration, shape (nq,).
        v: Velocity, shape (nv,).
    """

    _atan2 = staticmethod(atan2)

    def __init__(self, robot, q: np.ndarray, v: np.ndarray) -> None:
        self.robot = robot
        self.q, self.v = q, v
        model, data = robot.model, robot.data
        pin.forwardKinematics(model, data, q, v, np.zeros(robot.nv))
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        # everything is read out now: the shared Pinocchio data may be reused by the next state
        self._frames: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}
        for role, fid in robot.point_frames.items():
            J6 = pin.getFrameJacobian(model, data, fid, _LWA)
            acc = pin.getFrameClassicalAcceleration(model, data, fid, _LWA)
            self._frames[role] = (data.oMf[fid].translation.copy(), data.oMf[fid].rotation.copy(), J6,
                                  np.concatenate([acc.linear, acc.angular]))
        self._points: dict[str, tuple[Jet, Jet]] = {}
        self._pitches: dict[str, Jet] = {}

    def point(self, name: str) -> tuple[Jet, Jet]:
        """(x, z) jets of a point role, world frame [m]."""
        cached = self._points.get(name)
        if cached is not None:
            return cached
        pos, _, J6, drift6 = self._frames[name]
        vel = J6[:3] @ self.v
        result = (Jet(float(pos[0]), J6[0], float(vel[0]), float(drift6[0])),
                  Jet(float(pos[2]), J6[2], float(vel[2]), float(drift6[2])))
        self._points[name] = result
        return result

    def center_of_mass(self) -> tuple[Jet, Jet]:
        """(x, z) jets of the centre of mass [m] (Pinocchio's CoM, its Jacobian and acceleration)."""
        model, data = self.robot.model, self.robot.dynamics_data
        pin.centerOfMass(model, data, self.q, self.v, np.zeros(self.robot.nv))
        com, vcom, acom = data.com[0].copy(), data.vcom[0].copy(), data.acom[0].copy()
        J = pin.jacobianCenterOfMass(model, data, self.q)
        return (Jet(float(com[0]), J[0].copy(), float(vcom[0]), float(acom[0])),
                Jet(float(com[2]), J[2].copy(), float(vcom[2]), float(acom[2])))

    def joint_output(self, name: str) -> Jet:
        """A robot-declared linear output sum_j c_j q_j (Zhao (25)) as a jet [rad]."""
        c = self.robot.output_coefficients(name)
        return Jet(float(c @ self.q), c, float(c @ self.v), 0.0)

    def length(self, segment: str) -> float:
        return self.robot.lengths[segment]

    def frame_jacobian(self, name: str, rows: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
        """Rows (0=x, 2=z, 4=pitch about y) of a point's Jacobian (k, nv) and their drift (k,).

        The pitch row is negated so that it is the counter-clockwise pitch rate.
        """
        _, _, J6, drift6 = self._frames[name]
        sign = np.array([-1.0 if r == 4 else 1.0 for r in rows])
        return J6[list(rows)] * sign[:, None], drift6[list(rows)] * sign

    def frame_pitch(self, name: str) -> float:
        """Counter-clockwise pitch of a point's frame [rad]."""
        R = self._frames[name][1]
        return float(np.arctan2(R[2, 0], R[0, 0]))
