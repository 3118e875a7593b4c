"""The closed-loop hybrid system H^(alpha, eps) of Ames (19) / Zhao (3).

Combines the hybrid system (domains, guards, resets), the gait (outputs and walking
functions) and the human-inspired controllers into the vector field of each domain,
x = (q, v) -> (v, a0 + A u(q, v)), with the contact wrenches, outputs and inputs at any
state available for recording and admissibility checks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.control.human_inspired import (
    HumanInspiredController,
    OutputState,
    output_state,
)
from hzd_cli.model.dynamics.contact_dynamics import AffineDynamics, constrained_dynamics
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.kinematics import RobotKinematics

#: Baumgarte rate [1/s] that holds the contacts against integration drift.
BAUMGARTE_RATE = 20.0


@dataclass(frozen=True)
class Evaluation:
    """Everything at one state of one domain.

    Attributes:
        xdot: (v, vdot), shape (2 nv,).
        u: Inputs (m,) [N m].
        wrench: Constraint forces (k,) [N] (closures then contacts).
        outputs: The human-inspired outputs.
        dynamics: The affine dynamics.
        kinematics: The robot kinematics.
    """

    xdot: np.ndarray
    u: np.ndarray
    wrench: np.ndarray
    outputs: OutputState
    dynamics: AffineDynamics
    kinematics: RobotKinematics


class ClosedLoop:
    """The closed-loop system: one controller per domain.

    Args:
        system: The domain cycle.
        gait: The gait parameters.
        epsilon: Controller gain eps [1/s].
        y1_gain: Gain of the relative degree one row [1/s] (default 2 eps, Ames (17)).
        controllers: One controller per domain instead of the human-inspired ones (e.g.
            :class:`hzd_cli.model.control.pd_tracking.PDTracking`); anything with ``control(outputs,
            dynamics, kinematics, check)``.
    """

    def __init__(self, system: HybridSystem, gait: Gait, epsilon: float, y1_gain: float | None = None,
                 controllers: list | None = None) -> None:
        self.system = system
        self.robot = system.robot
        self.gait = system.gait_for(gait)
        self.epsilon = float(epsilon)
        self.controllers = controllers or [HumanInspiredController(d.name, d.actuation, epsilon, y1_gain)
                                           for d in system.domains]

    @property
    def n(self) -> int:
        return self.robot.nq

    def evaluate(self, i: int, x: np.ndarray, tau_start: float, anchor: np.ndarray | None,
                 check: bool = False) -> Evaluation:
        """State derivative and all quantities at x in domain i (``check``: decoupling conditioning)."""
        n = self.n
        q, v = x[:n], x[n:]
        domain = self.system.domains[i]
        kin = RobotKinematics(self.robot, q, v)
        dyn = constrained_dynamics(kin, domain.contacts, domain.B, anchor, BAUMGARTE_RATE if anchor is not None else 0.0)
        outputs = output_state(kin, self.gait, self.gait.outputs_of(i), tau_start)
        u = self.controllers[i].control(outputs, dyn, kin, check)
        vdot = dyn.acceleration(u)
        return Evaluation(np.concatenate([v, vdot]), u, dyn.wrench(u), outputs, dyn, kin)

    def tau_start(self, x: np.ndarray) -> float:
        """y_sa(theta+) of Ames (15) for a step beginning at x: the gait's constant offset, or
        (without one) y_sa at x itself."""
        if self.gait.tau_offset is not None:
            return self.gait.tau_offset
        kin = RobotKinematics(self.robot, x[:self.n], x[self.n:])
        return output(self.gait.velocity_output)(kin).value

    def guard(self, i: int, x: np.ndarray, tau_start: float, anchor: np.ndarray | None) -> float:
        """h of domain i's guard at x (height [m] or normal force [N])."""
        domain = self.system.domains[i]
        if domain.spec.guard[0] == "height":
            kin = RobotKinematics(self.robot, x[:self.n], x[self.n:])
            return domain.guard(kin, None, None)
        ev = self.evaluate(i, x, tau_start, anchor)
        return domain.guard(ev.kinematics, ev.dynamics, ev.u)
