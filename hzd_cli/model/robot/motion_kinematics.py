"""The robot's kinematics along a motion (q, v, a) as Taylor jets, with exact derivatives.

The counterpart of :class:`hzd_cli.model.robot.kinematics.RobotKinematics` for a
direct-collocation NLP: every point coordinate is a
:class:`~hzd_cli.model.outputs.taylor_jet.TaylorJet` whose value, Jacobian, velocity and classical
acceleration come from Pinocchio, and whose derivatives d(J v)/dq, d(J a + Jdot v)/dq and
d(J a + Jdot v)/dv come from its analytical algorithms on the chain-base model
(:mod:`hzd_cli.model.robot.derivative_model`):

* points: ``getPointClassicAccelerationDerivatives`` (LOCAL_WORLD_ALIGNED) after
  ``computeForwardKinematicsDerivatives(q, v, a)``: the derivatives of the *classical*
  acceleration of the point (not of the spatial acceleration's linear part, which differs
  by omega x v), and as its first output d(J v)/dq;
* frame pitch (flat contacts): the angular rows of ``getFrameVelocityDerivatives`` and
  ``getFrameAccelerationDerivatives`` (angular spatial and classical accelerations agree);
* centre of mass: ``computeCentroidalDynamicsDerivatives``, whose linear rows divided by
  the total mass are d(vcom)/dq and the derivatives of acom = d(m vcom)/dt / m.
  (``getCenterOfMassVelocityDerivatives`` divides by subtree masses and returns NaN on
  ATRIAS, whose motor and rotor bodies carry rotational inertia only; it has no
  acceleration counterpart.)

Segment pitches are atan2 jets of their two points, as in RobotKinematics, so outputs
(:mod:`hzd_cli.model.outputs.definitions`) evaluate to Taylor jets unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.outputs.taylor_jet import TaylorJet, atan2
from hzd_cli.model.robot.derivative_model import derivative_model
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import COMPONENT_ROWS
from hzd_cli.model.robot.segment_pitches import SegmentPitches

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass(frozen=True)
class ContactTerms:
    """Stacked holonomic constraints c(q) along a motion: loop closures, then contacts.

    Rows are ordered as :func:`hzd_cli.model.dynamics.contact_dynamics.contact_constraints` orders
    them (Zhao (12)-(13)): the closure rows C q, then per contact its world x, z and
    counter-clockwise pitch rows as its type declares. k rows in all.

    Attributes:
        position: c (k,) [m, rad].
        jacobian: Jc = dc/dq (k, nv).
        velocity: Jc v (k,) [m/s, rad/s].
        velocity_q: d(Jc v)/dq (k, nv); d(Jc v)/dv = Jc.
        acceleration: Jc a + Jcdot v (k,) [m/s^2, rad/s^2].
        acceleration_q: its derivative in q (k, nv).
        acceleration_v: its derivative in v (k, nv); in a it is Jc.
        rows: Contact role -> slice of its rows.
    """

    position: np.ndarray
    jacobian: np.ndarray
    velocity: np.ndarray
    velocity_q: np.ndarray
    acceleration: np.ndarray
    acceleration_q: np.ndarray
    acceleration_v: np.ndarray
    rows: dict[str, slice]


def contact_components(robot, role: str) -> tuple[str, list[int], np.ndarray]:
    """A contact's point role, its rows of a 6-row LOCAL_WORLD_ALIGNED quantity and their signs.

    Rows 0 = x, 2 = z, 4 = rotation about y; the pitch row is negated to be counter-clockwise.
    """
    spec = robot.description.contacts[role]
    rows = [COMPONENT_ROWS[c] for c in CONTACT_TYPES[spec.type]]
    return spec.point, rows, np.array([-1.0 if r == 4 else 1.0 for r in rows])


class MotionKinematics(SegmentPitches):
    """Kinematics of ``robot`` along (q, v, a); implements the outputs' Kinematics protocol.

    Args:
        robot: The robot (:class:`hzd_cli.model.robot.robot.Robot`).
        q: Configuration (nq,).
        v: Velocity (nv,).
        a: Acceleration (nv,).

    Everything is read out of Pinocchio's data at construction, so the shared data may be
    reused by the next state; the centre of mass is computed when asked for.
    """

    _atan2 = staticmethod(atan2)

    def __init__(self, robot, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> None:
        self.robot = robot
        self.q, self.v, self.a = np.asarray(q, dtype=float), np.asarray(v, dtype=float), np.asarray(a, dtype=float)
        self._dm = dm = derivative_model(robot)
        model, data = dm.model, dm.kinematics_data
        pin.computeForwardKinematicsDerivatives(model, data, self.q, self.v, self.a)
        pin.updateFramePlacements(model, data)
        self._linear = {role: self._read_point(*anchor) for role, anchor in dm.anchors.items()}
        self._angular = {spec.point: self._read_pitch(dm.frames[spec.point])
                         for spec in robot.description.contacts.values() if spec.type == "flat"}
        self._points: dict[str, tuple[TaylorJet, TaylorJet]] = {}
        self._pitches: dict[str, TaylorJet] = {}

    def _read_point(self, fid: int, joint: int, placement: pin.SE3) -> tuple:
        """Position, J v, classical acceleration (3,) and the (3, nv) blocks J,
        d(Jv)/dq and the acceleration's q and v derivatives, of the frame ``fid`` on ``joint``."""
        model, data = self._dm.model, self._dm.kinematics_data
        v_q, a_q, a_v, J = pin.getPointClassicAccelerationDerivatives(model, data, joint, placement, _LWA)
        acc = pin.getFrameClassicalAcceleration(model, data, fid, _LWA).linear
        return data.oMf[fid].translation.copy(), J @ self.v, acc.copy(), (J, v_q, a_q, a_v)

    def _read_pitch(self, fid: int) -> tuple[np.ndarray, ...]:
        """The same for the counter-clockwise pitch of a frame (scalars and (nv,) rows)."""
        model, data = self._dm.model, self._dm.kinematics_data
        w_q, J = pin.getFrameVelocityDerivatives(model, data, fid, _LWA)
        _, dw_q, dw_v, _ = pin.getFrameAccelerationDerivatives(model, data, fid, _LWA)
        dw = pin.getFrameAcceleration(model, data, fid, _LWA).angular
        R = data.oMf[fid].rotation
        return (float(np.arctan2(R[2, 0], R[0, 0])), -J[4], float(-J[4] @ self.v), -w_q[4], float(-dw[1]),
                -dw_q[4], -dw_v[4])

    # -- the Kinematics protocol ----------------------------------------------
    def point(self, name: str) -> tuple[TaylorJet, TaylorJet]:
        """(x, z) jets of a point role, world frame [m]."""
        cached = self._points.get(name)
        if cached is None:
            pos, vel, acc, blocks = self._linear[name]
            cached = self._points[name] = tuple(
                TaylorJet.of_rows(float(pos[r]), float(vel[r]), float(acc[r]), np.array([b[r] for b in blocks]))
                for r in (0, 2))
        return cached

    def length(self, segment: str) -> float:
        """Length of a segment at the neutral configuration [m]."""
        return self.robot.lengths[segment]

    def joint_output(self, name: str) -> TaylorJet:
        """A robot-declared linear output sum_j c_j q_j (Zhao (25)) as a jet [rad]."""
        c = self.robot.output_coefficients(name)
        return TaylorJet.linear(c, self.q, self.v, self.a)

    def center_of_mass(self) -> tuple[TaylorJet, TaylorJet]:
        """(x, z) jets of the centre of mass [m], from the centroidal dynamics derivatives.

        The linear centroidal momentum is m vcom, so its derivatives divided by the total
        mass m give d(vcom)/dq, d(acom)/dq, d(acom)/dv and Jcom = d(acom)/da exactly.
        """
        model, data, mass = self._dm.model, self._dm.com_data, self._dm.total_mass
        dh_dq, dhdot_dq, dhdot_dv, dhdot_da = pin.computeCentroidalDynamicsDerivatives(model, data, self.q, self.v,
                                                                                      self.a)
        com = pin.centerOfMass(model, data, self.q, self.v, self.a)
        vcom, acom = data.vcom[0], data.acom[0]
        return tuple(TaylorJet(float(com[r]), dhdot_da[r] / mass, float(vcom[r]), dh_dq[r] / mass, float(acom[r]),
                               dhdot_dq[r] / mass, dhdot_dv[r] / mass) for r in (0, 2))

    # -- constraints ------------------------------------------------------------
    def contact_terms(self, contacts: tuple[str, ...]) -> ContactTerms:
        """The stacked constraint rows (closures, then ``contacts``) with their derivatives."""
        C, nv = self.robot.closure_matrix, self.robot.nv
        zero = np.zeros((C.shape[0], nv))
        blocks = [(C @ self.q, C, C @ self.v, zero, C @ self.a, zero, zero)]
        rows, start = {}, C.shape[0]
        for role in contacts:
            point, components, signs = contact_components(self.robot, role)
            blocks.append(self._contact_block(point, components, signs))
            rows[role] = slice(start, start + len(components))
            start += len(components)
        parts = [np.concatenate([b[i] for b in blocks]) for i in range(7)]
        return ContactTerms(*parts, rows)

    def _contact_block(self, point: str, components: list[int], signs: np.ndarray) -> tuple[np.ndarray, ...]:
        """The 7 stacked quantities of one contact's rows (world x, z from the point, pitch)."""
        pos, vel, acc, blocks = self._linear[point]
        out = [[], [], [], [], [], [], []]
        for r, sign in zip(components, signs):
            values = self._angular[point] if r == 4 else (pos[r], blocks[0][r], vel[r], blocks[1][r], acc[r],
                                                         blocks[2][r], blocks[3][r])
            for i, value in enumerate(values):
                out[i].append(value if r == 4 else sign * value)
        return tuple(np.array(o, dtype=float) for o in out)

