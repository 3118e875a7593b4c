"""Canonical (stance/swing) against physical (left/right) labels of a walking robot.

hzd writes every step with the stance leg on the YAML's ``stance`` side and relabels the
state at each foot strike, q -> R q (Ames (8)). An engine keeps its physical legs, so on
every second step its state is the relabelled one: canonical q_c = R q. Actuators follow:
the canonical actuator k acts on R b_k, which is +-b_j of a physical actuator j.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.errors import RobotModelError
from hzd_cli.model.dynamics.hybrid_system import swap_role
from hzd_cli.model.robot.robot import Robot


class StanceLabels:
    """The relabelling R and the actuator permutation it induces.

    Args:
        robot: The robot (its relabelling matrix R, (nq, nq)).
        columns: Rows b_k of the actuators (m, nv), in the engine's actuator order.
    """

    def __init__(self, robot: Robot, columns: np.ndarray) -> None:
        self.R = robot.relabel
        self.index, self.sign = _actuator_permutation(robot, columns)

    def canonical(self, x: np.ndarray, odd: bool) -> np.ndarray:
        """A physical position or velocity vector (nq,) in canonical labels (R x on odd steps)."""
        return self.R @ x if odd else x

    physical = canonical  # R R = I: the same map back

    def role(self, role: str, odd: bool) -> str:
        """The point role whose physical point plays canonical ``role`` on this step."""
        return swap_role(role) if odd else role

    def to_physical(self, u: np.ndarray, odd: bool) -> np.ndarray:
        """Canonical actuator values (m,) as the engine's actuators' values."""
        if not odd:
            return u
        out = np.empty_like(u)
        out[self.index] = self.sign * u
        return out

    def to_canonical(self, u: np.ndarray, odd: bool) -> np.ndarray:
        """The engine's actuator values (m,) in canonical order."""
        return self.sign * u[self.index] if odd else u


def _actuator_permutation(robot: Robot, columns: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each actuator k the actuator j and sign s with R b_k = s b_j."""
    index, sign = [], []
    for k, b in enumerate(columns):
        mirrored = robot.relabel @ b
        for j, other in enumerate(columns):
            for s in (1.0, -1.0):
                if np.allclose(mirrored, s * other, atol=1e-12):
                    index.append(j)
                    sign.append(s)
                    break
            else:
                continue
            break
        else:
            raise RobotModelError(f"relabelling maps actuator {k}'s column onto no actuator of the domain: the legs' "
                                  "actuators are not mirror images", file=robot.description.path, name="relabel")
    return np.array(index), np.array(sign)
