"""The bipedal spring-mass (SLIP) model: its parameters and Zhao (1), Geyer et al. 2006.

The model (Geyer, Seyfarth and Blickhan 2006, "Compliant leg behaviour explains basic
dynamics of walking and running", Zhao's ref. 29): a point mass m on two massless linear
spring legs of rest length r0 and stiffness k. Zhao (1):

    p_com'' = (F_R(p_com) + F_L(p_com)) / m - g e_z,    F = k (r0 - l) (p_com - p_foot) / l,

with l = |p_com - p_foot| for a leg on the ground and F = 0 for a leg in the air. State
s = (x, z, x', z') [m, m, m/s, m/s] of the mass in the ground frame; feet are points on the
ground (z = 0) given by their x [m]. The domains and their transitions are
:mod:`~hzd_cli.model.slip.domains`'; this module is only the vector field and the energy,
which the gait search conserves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Gravitational acceleration [m/s^2].
GRAVITY = 9.81


@dataclass(frozen=True)
class SlipModel:
    """Parameters of the bipedal spring-mass model.

    Attributes:
        mass: m [kg].
        stiffness: k of each leg [N/m].
        rest_length: r0 [m].
        touchdown_angle: alpha_TD, the swing leg's angle to the ground at touch-down [rad].
        gravity: g [m/s^2].
    """

    mass: float
    stiffness: float
    rest_length: float
    touchdown_angle: float
    gravity: float = GRAVITY

    @property
    def touchdown_height(self) -> float:
        """Height of the mass at touch-down, r0 sin(alpha_TD) [m]."""
        return self.rest_length * math.sin(self.touchdown_angle)

    def leg_length(self, s: np.ndarray, foot: float) -> float:
        """|p_com - p_foot| [m] of a leg on the ground at x = foot."""
        return math.hypot(s[0] - foot, s[1])

    def leg_force(self, s: np.ndarray, foot: float) -> np.ndarray:
        """Spring force on the mass (2,) [N], k (r0 - l) (p - p_foot) / l (Zhao (1))."""
        return np.array(self._force(s, foot))

    def _force(self, s: np.ndarray, foot: float) -> tuple[float, float]:
        dx, dz = s[0] - foot, s[1]
        length = math.hypot(dx, dz)
        scale = self.stiffness * (self.rest_length - length) / length
        return scale * dx, scale * dz

    def rhs(self, t: float, s: np.ndarray, feet: tuple[float, ...]) -> list[float]:
        """s' (4,) for the legs on the ground at ``feet`` (Zhao (1))."""
        fx, fz = 0.0, 0.0
        for foot in feet:
            gx, gz = self._force(s, foot)
            fx, fz = fx + gx, fz + gz
        return [s[2], s[3], fx / self.mass, fz / self.mass - self.gravity]

    def energy(self, s: np.ndarray, feet: tuple[float, ...]) -> float:
        """Kinetic + gravitational + spring energy [J] with the legs at ``feet`` on the ground."""
        springs = sum(0.5 * self.stiffness * (self.rest_length - self.leg_length(s, f)) ** 2 for f in feet)
        return 0.5 * self.mass * (s[2] ** 2 + s[3] ** 2) + self.mass * self.gravity * s[1] + springs

    def apex_energy(self, height: float, speed: float) -> float:
        """Energy [J] of the mass at VLO (leg vertical, compressed to ``height``) moving at ``speed`` [m/s]."""
        return 0.5 * self.mass * speed ** 2 + self.mass * self.gravity * height + \
            0.5 * self.stiffness * (self.rest_length - height) ** 2
