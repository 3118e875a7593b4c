"""What the engine's contacts do at one instant: normal force, penetration, the contact points' motion.

Read from MuJoCo's contact list (the spheres of :mod:`~hzd_cli.model.validation.mujoco_model`
against the ground) and from the bodies carrying the YAML's contact points (each point is its
body's origin).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.mujoco_model import MujocoRobot


@dataclass(frozen=True)
class ContactReading:
    """Per contact point role, in the order of ``roles``.

    Attributes:
        roles: Point roles, shape (k,).
        normal_force: Normal force of its sphere on the ground [N] (0 without contact), (k,).
        depth: Penetration of its sphere into the ground [m] (0 without contact), (k,).
        position: World (x, z) of the point [m], (k, 2).
        velocity: World (x, z) velocity of the point [m/s], (k, 2).
    """

    roles: tuple[str, ...]
    normal_force: np.ndarray
    depth: np.ndarray
    position: np.ndarray
    velocity: np.ndarray


class ContactSensor:
    """Reads :class:`ContactReading` from the engine's data.

    Args:
        robot: The MuJoCo copy.
    """

    def __init__(self, robot: MujocoRobot) -> None:
        self.roles = tuple(robot.contact_geoms)
        self.geoms = np.array([robot.contact_geoms[r] for r in self.roles])
        self.bodies = robot.model.geom_bodyid[self.geoms]
        self.model = robot.model
        self._wrench = np.zeros(6)
        self._jacobian = np.zeros((3, robot.model.nv))

    def read(self, data: Any) -> ContactReading:
        """The contacts of ``data`` (its kinematics and collisions current: after ``mj_step1``)."""
        mj = mujoco_module()
        k = len(self.roles)
        force, depth = np.zeros(k), np.zeros(k)
        for c in range(data.ncon):
            contact = data.contact[c]
            hits = np.flatnonzero((self.geoms == contact.geom1) | (self.geoms == contact.geom2))
            if hits.size == 0:
                continue
            mj.mj_contactForce(self.model, data, c, self._wrench)
            force[hits[0]] += self._wrench[0]
            depth[hits[0]] = max(depth[hits[0]], -float(contact.dist))
        position = data.xpos[self.bodies][:, [0, 2]].copy()
        velocity = np.zeros((k, 2))
        for i, body in enumerate(self.bodies):
            mj.mj_jacBody(self.model, data, self._jacobian, None, int(body))   # at the body's origin, the point
            velocity[i] = (self._jacobian @ data.qvel)[[0, 2]]
        return ContactReading(self.roles, force, depth, position, velocity)
