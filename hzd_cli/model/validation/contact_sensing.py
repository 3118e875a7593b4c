"""What the engine's contacts do: which points touch, how deep, how they move, and the force on them.

Read from MuJoCo's contact list (the spheres of :mod:`~hzd_cli.model.validation.mujoco_model`
against the ground) and from the bodies carrying the YAML's contact points (each point is its
body's origin).

Two instants of a physics step have to be kept apart. After ``mj_step1`` the contact list is
the current state's, but ``efc_force`` is not solved yet: MuJoCo places the constraint arrays in
its arena right after the contact list, so they hold an earlier step's forces, shifted when a
contact appears or vanishes. Read there, Bolt's
striking foot read 0 N, then -0.03 N, at every second strike while MuJoCo applied 220 N and 177 N
(the strike seen 1 ms late), and at the other strikes both feet read the forces of the strike
before, 0.65 s earlier (309 N on the trailing foot, which MuJoCo gave 0 N). So
:meth:`ContactSensor.read` (after ``mj_step1``) reports touching by geometry (the sphere
penetrates the ground), and :meth:`ContactSensor.normal_forces` (after ``mj_step2``, whose solve
is done and whose contact list is still the step's start state's) the forces MuJoCo applied over
the step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.mujoco_model import MujocoRobot


@dataclass(frozen=True)
class ContactReading:
    """Per contact point role, in the order of ``roles``, at the state after ``mj_step1``.

    Attributes:
        roles: Point roles, shape (k,).
        touching: Whether its sphere penetrates the ground (MuJoCo holds the contact in this step), (k,).
        depth: Penetration of its sphere into the ground [m] (0 without contact), (k,).
        position: World (x, z) of the point [m], (k, 2).
        velocity: World (x, z) velocity of the point [m/s], (k, 2).
    """

    roles: tuple[str, ...]
    touching: np.ndarray
    depth: np.ndarray
    position: np.ndarray
    velocity: np.ndarray


class ContactSensor:
    """Reads :class:`ContactReading` and the applied normal forces from the engine's data.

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

    def _contacts(self, data: Any):
        """(contact index, role index) of each contact of a sphere in ``data``'s contact list."""
        for c in range(data.ncon):
            contact = data.contact[c]
            hits = np.flatnonzero((self.geoms == contact.geom1) | (self.geoms == contact.geom2))
            if hits.size:
                yield c, int(hits[0])

    def read(self, data: Any) -> ContactReading:
        """The contacts of ``data`` (its kinematics and collisions current: after ``mj_step1``)."""
        mj = mujoco_module()
        k = len(self.roles)
        touching, depth = np.zeros(k, dtype=bool), np.zeros(k)
        for c, i in self._contacts(data):
            penetration = -float(data.contact[c].dist)
            touching[i] = touching[i] or penetration > 0.0
            depth[i] = max(depth[i], penetration)
        position = data.xpos[self.bodies][:, [0, 2]].copy()
        velocity = np.zeros((k, 2))
        for i, body in enumerate(self.bodies):
            mj.mj_jacBody(self.model, data, self._jacobian, None, int(body))   # at the body's origin, the point
            velocity[i] = (self._jacobian @ data.qvel)[[0, 2]]
        return ContactReading(self.roles, touching, depth, position, velocity)

    def normal_forces(self, data: Any) -> np.ndarray:
        """Normal force of each sphere on the ground [N] (0 without contact), (k,), that MuJoCo applied
        over the physics step just taken (``data`` after ``mj_step2``: its solve, its contact list)."""
        mj = mujoco_module()
        force = np.zeros(len(self.roles))
        for c, i in self._contacts(data):
            mj.mj_contactForce(self.model, data, c, self._wrench)
            force[i] += self._wrench[0]
        return force
