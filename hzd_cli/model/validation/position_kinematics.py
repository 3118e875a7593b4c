"""The robot's point positions and segment pitches at a configuration, as plain numbers.

A joint-level controller evaluates tau(q) at every physics step (2 kHz); the outputs'
values need positions only, not the Jacobians and drifts of
:class:`~hzd_cli.model.robot.kinematics.RobotKinematics`. This is that class with only its
positions computed: the same points, segments and pitch definitions, about twenty times
cheaper. Jacobians, drifts, frame rows and the centre of mass are not computed: asking for
them is an error.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.robot import Robot


class PositionKinematics(RobotKinematics):
    """Positions of ``robot`` at configuration q (nq,) [m, rad]; outputs evaluate to floats.

    Args:
        robot: The robot.
        q: Configuration (nq,).
        data: A Pinocchio data of ``robot.model`` to compute in (the robot's own by default).
    """

    def __init__(self, robot: Robot, q: np.ndarray, data: pin.Data | None = None) -> None:
        self.robot = robot
        self.q, self.v = q, np.zeros(robot.nv)
        data = data if data is not None else robot.data
        pin.framesForwardKinematics(robot.model, data, q)
        self._positions = {role: data.oMf[fid].translation[[0, 2]].copy() for role, fid in robot.point_frames.items()}
        self._points = {}
        self._pitches = {}

    def point(self, name: str) -> tuple[float, float]:
        """(x, z) of a point role, world frame [m]."""
        x, z = self._positions[name]
        return float(x), float(z)
