"""The outputs of a fully or over-actuated domain after its entry, in closed form.

The input/output linearizing controller (Ames (17), Zhao (32)) makes the outputs of such a
domain obey linear dynamics whatever the state they start from:

    d/dt y1 = -k1 y1,                      (y1 = d y_sa/dt - v_hip)
    d^2/dt^2 y2 = -2 eps d/dt y2 - eps^2 y2,

so from the entry values (y1_0, y2_0, dy2_0) and xi_1(0) = y_sa at the entry,

    xi_2(t) = v_hip + y1_0 exp(-k1 t),
    xi_1(t) = xi_1(0) + v_hip t + y1_0 (1 - exp(-k1 t)) / k1,
    y2(t)   = (y2_0 + (dy2_0 + eps y2_0) t) exp(-eps t),
    dy2(t)  = (dy2_0 - eps (dy2_0 + eps y2_0) t) exp(-eps t).

With the domain's holonomic constraints, (xi_1, y2) fix the configuration and (xi_2, dy2)
the velocity: the state the closed loop reaches at hip position xi_1 is the point of the
surface {y2 = y2(t), dy2 = dy2(t)} at xi_2(t), t = t(xi_1). Zhao's construction of the
points of PZ_{v+} (Appendix A) assumes y1_0 = 0 ("eps large enough"); with this the points
are those the simulated gait passes, so its constraints hold along the simulated step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InfeasibleError


@dataclass(frozen=True)
class OutputTransient:
    """Entry values of a domain's outputs and the closed loop's gains.

    Attributes:
        hip: xi_1 at the entry [m].
        y1: y1 at the entry [m/s].
        y2: Relative degree two outputs at the entry (p,) [rad].
        dy2: Their rates (p,) [rad/s].
        v_hip: Desired hip velocity [m/s].
        k1: Gain of the relative degree one row [1/s].
        epsilon: eps [1/s].
    """

    hip: float
    y1: float
    y2: np.ndarray
    dy2: np.ndarray
    v_hip: float
    k1: float
    epsilon: float

    def hip_at(self, t: float) -> float:
        """xi_1(t) [m]."""
        return self.hip + self.v_hip * t + self.y1 * (1.0 - math.exp(-self.k1 * t)) / self.k1

    def speed_at(self, t: float) -> float:
        """xi_2(t) [m/s]."""
        return self.v_hip + self.y1 * math.exp(-self.k1 * t)

    def outputs_at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(y2(t), dy2(t)), each (p,)."""
        e = math.exp(-self.epsilon * t)
        b = self.dy2 + self.epsilon * self.y2
        return (self.y2 + b * t) * e, (self.dy2 - self.epsilon * b * t) * e

    def time_at_hip(self, hip: float, domain: str) -> float:
        """t >= 0 with xi_1(t) = hip, by Newton's method (xi_1 increases while xi_2 > 0)."""
        t = max((hip - self.hip) / max(self.v_hip, 1e-9), 0.0)
        for _ in range(50):
            speed = self.speed_at(t)
            if speed <= 0.0:
                break
            step = (self.hip_at(t) - hip) / speed
            t -= step
            if abs(step) < 1e-14:
                if t < -1e-12:
                    break
                return max(t, 0.0)
        raise InfeasibleError(f"the hip does not reach {hip:.4f} m in domain '{domain}' (entry at {self.hip:.4f} m, "
                              f"y1 = {self.y1:.3g} m/s)", domain=domain)
