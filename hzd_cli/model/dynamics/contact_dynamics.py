"""Constrained dynamics of a domain, affine in the input: Zhao (12)-(14).

M(q) vdot + H(q, v) = B u + J(q)^T F,   J(q) vdot + J'(q, v) v = 0,

solved for vdot = a0 + A u and the stacked contact wrench F = F0 + Fu u with
F = -(J M^-1 J^T)^-1 (J' v + J M^-1 (B u - H)), Zhao (14). M (CRBA) and H (RNEA at zero
acceleration) come from Pinocchio, J and J' v from its frame Jacobians and classical
accelerations. Contact rows are world x, z (and pitch for a flat contact).

Constraint drift of a long integration is held by Baumgarte terms: the contact
acceleration is set to -2 w J v - w^2 (c - c_anchor) instead of zero, which changes
nothing on exact solutions (c = c_anchor, J v = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import COMPONENT_ROWS, RobotKinematics


@dataclass(frozen=True)
class AffineDynamics:
    """vdot = a0 + A u and contact wrench F = F0 + Fu u at one state.

    Attributes:
        a0: Acceleration at zero input, (nv,).
        A: Acceleration per unit input, (nv, m).
        F0: Stacked constraint forces at zero input, (k,) [N, N m]: loop closures, then contacts.
        Fu: Constraint forces per unit input, (k, m).
        contact_rows: For each contact role, the slice of its rows in F.
    """

    a0: np.ndarray
    A: np.ndarray
    F0: np.ndarray
    Fu: np.ndarray
    contact_rows: dict[str, slice]

    def acceleration(self, u: np.ndarray) -> np.ndarray:
        return self.a0 + self.A @ u

    def wrench(self, u: np.ndarray) -> np.ndarray:
        return self.F0 + self.Fu @ u


def contact_constraints(kin: RobotKinematics, contacts: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray,
                                                                                  np.ndarray, dict[str, slice]]:
    """Stacked constraint Jacobian (k, nv), drift J'v (k,), values (k,) and row slice per contact.

    The robot's loop closures (constant rows, zero drift) come first, then the contacts.
    """
    robot = kin.robot
    C = robot.closure_matrix
    blocks, drifts, positions = [C], [np.zeros(C.shape[0])], [C @ kin.q]
    rows, start = {}, C.shape[0]
    for role in contacts:
        spec = robot.description.contacts[role]
        components = CONTACT_TYPES[spec.type]
        J, drift = kin.frame_jacobian(spec.point, tuple(COMPONENT_ROWS[c] for c in components))
        x, z = kin.point(spec.point)
        value = {"x": x.value, "z": z.value}
        pos = [value[c] if c in value else kin.frame_pitch(spec.point) for c in components]
        blocks.append(J)
        drifts.append(drift)
        positions.append(np.asarray(pos))
        rows[role] = slice(start, start + J.shape[0])
        start += J.shape[0]
    return np.vstack(blocks), np.concatenate(drifts), np.concatenate(positions), rows


def normal_index(robot, role: str) -> int:
    """Index of the vertical (normal) component within a contact's rows."""
    return CONTACT_TYPES[robot.description.contacts[role].type].index("z")


def constrained_dynamics(kin: RobotKinematics, contacts: tuple[str, ...], B: np.ndarray,
                         anchor: np.ndarray | None = None, stiffness: float = 0.0) -> AffineDynamics:
    """Affine constrained dynamics at the kinematics' state.

    Args:
        kin: Kinematics at (q, v) (its Pinocchio data is not modified).
        contacts: Active contact roles.
        B: Actuation matrix (nv, m).
        anchor: Contact positions the Baumgarte term pulls towards (k,), or None.
        stiffness: Baumgarte rate w [1/s] (0: no stabilization).

    The robot's springs and dampers enter as passive generalized forces.
    """
    robot = kin.robot
    data = robot.dynamics_data
    M = pin.crba(robot.model, data, kin.q)
    M = np.triu(M) + np.triu(M, 1).T
    h = pin.nonLinearEffects(robot.model, data, kin.q, kin.v).copy()
    passive = robot.passive_forces(kin.q, kin.v)
    if passive is not None:
        h = h - passive
    J, drift, pos, rows = contact_constraints(kin, contacts)
    m = B.shape[1]
    solved = np.linalg.solve(M, np.column_stack([-h, B, J.T]))   # M^-1 [-h, B, J^T] in one factorization
    Mi_h, Mi_B, Mi_Jt = solved[:, 0], solved[:, 1:1 + m], solved[:, 1 + m:]
    if J.shape[0] == 0:
        return AffineDynamics(Mi_h, Mi_B, np.zeros(0), np.zeros((0, m)), rows)
    gamma = drift.copy()
    if stiffness > 0.0:
        gamma += 2.0 * stiffness * (J @ kin.v)
        if anchor is not None:
            gamma += stiffness**2 * (pos - anchor)
    forces = -np.linalg.solve(J @ Mi_Jt, np.column_stack([J @ Mi_h + gamma, J @ Mi_B]))
    F0, Fu = forces[:, 0], forces[:, 1:]
    return AffineDynamics(Mi_h + Mi_Jt @ F0, Mi_B + Mi_Jt @ Fu, F0, Fu, rows)
