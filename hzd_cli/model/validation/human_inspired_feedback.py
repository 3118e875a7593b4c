"""The human-inspired controller as a validation controller: hzd's model, the engine's state.

``hzd validate --controller io`` closes the loop the gait's stability belongs to: at every
physics step the input/output linearizing law of Ames (17) / Zhao (32), (34),

    u = -A_dec^-1 ([L_f y1; L_f^2 y2] + [k1 y1; 2 eps L_f y2 + eps^2 y2]),

is evaluated by Pinocchio (:meth:`ClosedLoop.evaluate`: the domain's constrained dynamics with
its contacts and closures held, the gait's outputs and walking functions) at the engine's
state in canonical labels, and applied as the actuators' torques (clamped to their limits,
held over the physics step). The controller's model is hzd's; the dynamics the torques act
on, the contacts, friction and impacts are MuJoCo's. A model error common to the gait and
the controller is therefore not seen by hzd's simulation but is by the engine, whose copy
of the robot is read from the URDF by MuJoCo (a test scales a link in the engine only).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.simulation.closed_loop import ClosedLoop


class HumanInspiredFeedback:
    """u(q, v) of the gait's human-inspired controllers at an engine state.

    Args:
        loop: hzd's closed loop of the gait (its robot, domains, gait and eps).
    """

    def __init__(self, loop: ClosedLoop) -> None:
        self.loop = loop

    def torques(self, domain: int, q: np.ndarray, v: np.ndarray, tau_start: float) -> np.ndarray:
        """Inputs (m,) [N m] of domain ``domain``'s controller at canonical q (nq,) [m, rad],
        v (nv,) [m/s, rad/s], for a step that began at y_sa = ``tau_start`` [m] (Ames (15)).

        Raises:
            SingularDecouplingError: the decoupling matrix is singular at this state.
        """
        return self.loop.evaluate(domain, np.concatenate([q, v]), tau_start, None).u
