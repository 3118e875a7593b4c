"""Plastic impact: the post-impact velocity of Ames (4) / Zhao (18) from Pinocchio.

q' = q and v+ = (I - M^-1 J^T (J M^-1 J^T)^-1 J) v- with J the Jacobian of the contacts
that hold after the impact (the new stance foot, or heel and toe): the impacting points
stop (no rebound, no slip), and M (v+ - v-) = J^T Lambda with the contact impulse Lambda
(world x, z[, pitch] per contact) from ``pinocchio.impulseDynamics``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.dynamics.contact_dynamics import contact_constraints, normal_index
from hzd_cli.model.robot.kinematics import RobotKinematics

#: Tensile normal impulse a held contact may take, relative to the impact's largest normal
#: impulse: a contact the impact barely holds (AMBER2's trailing toe at the heel strike, measured
#: -1.2e-3 N s against 4.7 N s at the heel, nearly insensitive to the gait's parameters) is at the
#: boundary between held and released, where both give the same post-impact state to that order.
IMPULSE_TOLERANCE = 1e-3


@dataclass(frozen=True)
class ImpactResult:
    """Post-impact velocity (nv,), the impulse (k,) [N s] (loop closures first, then the
    contacts), the row slice of each contact and the index of its normal component."""

    v_plus: np.ndarray
    impulse: np.ndarray
    rows: dict[str, slice]
    normal: dict[str, int]

    def normal_impulse(self, role: str) -> float:
        """Vertical impulse on a contact [N s] (positive: the ground pushes up, compressive)."""
        return float(self.impulse[self.rows[role]][self.normal[role]])

    def compressive_margin(self, role: str) -> float:
        """The normal impulse on a contact plus IMPULSE_TOLERANCE times the impact's largest one
        [N s]: negative where the ground pulls, beyond that tolerance."""
        largest = max(abs(self.normal_impulse(r)) for r in self.rows)
        return self.normal_impulse(role) + IMPULSE_TOLERANCE * largest


def plastic_impact(robot, q: np.ndarray, v_minus: np.ndarray, contacts: tuple[str, ...]) -> ImpactResult:
    """Ames (4): velocity after the contacts ``contacts`` are established at configuration q."""
    kin = RobotKinematics(robot, q, v_minus)
    J, _, _, rows = contact_constraints(kin, contacts)
    data = robot.dynamics_data
    v_plus = pin.impulseDynamics(robot.model, data, q, v_minus, J, 0.0, 0.0).copy()
    return ImpactResult(v_plus, np.asarray(data.impulse_c).copy(), rows,
                        {role: normal_index(robot, role) for role in contacts})
