"""The human-inspired input/output linearizing controller, Ames (16)-(18), Zhao (32)-(34).

With vdot = a0 + A u from the constrained dynamics, every output jet y gives
ydot = J v and yddot = J vdot + drift, so the Lie derivatives are
L_f y1 = J_sa a0 + drift_sa, L_f^2 y2 = J_2 a0 + drift_2, L_g y1 = J_sa A, L_g L_f y2 = J_2 A.
The control law (17) solves
    A_dec u = -([L_f y1; L_f^2 y2] + [k1 y1; 2 eps L_f y2 + eps^2 y2]),
with k1 = 2 eps in Ames (17) and k1 = eps in Zhao (32); under-actuated domains drop the
first row (Ames Sect. 6, Zhao (34)). Over-actuated domains take the least-norm input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import SingularDecouplingError
from hzd_cli.model.dynamics.contact_dynamics import AffineDynamics
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.jet import Jet, apply
from hzd_cli.model.robot.kinematics import RobotKinematics

#: Decoupling matrices with a larger condition number are reported as singular.
MAX_CONDITION = 1e10


@dataclass(frozen=True)
class OutputState:
    """The human-inspired outputs at one state (Ames (16)).

    Attributes:
        tau: State-based time tau(q) [s] (Ames (15)) as a jet.
        velocity: y_sa as a jet (its rate is y_a,1 of (13)).
        y1: Relative degree one output dy_sa/dt - v_hip [m/s] (0.0 where unused).
        actual: Position outputs y_a,2 as jets.
        y2: Relative degree two outputs y_a,2 - y_d,2(tau) as jets.
    """

    tau: Jet
    velocity: Jet
    y1: float
    actual: tuple[Jet, ...]
    y2: tuple[Jet, ...]


def output_state(kin: RobotKinematics, gait: Gait, names: tuple[str, ...], tau_start: float) -> OutputState:
    """Evaluate y1, y2 and tau at the kinematics' state.

    Args:
        kin: Robot kinematics at (q, v).
        gait: The gait's walking functions.
        names: Position outputs of this domain.
        tau_start: y_sa(q+) at the beginning of the step [m] (Ames (15)).
    """
    velocity = output(gait.velocity_output)(kin)
    tau = (velocity - tau_start) * (1.0 / gait.v_hip)
    actual, y2 = [], []
    for name in names:
        ya = output(name)(kin)
        yd, dyd, ddyd = gait.desired(name, tau.value)
        actual.append(ya)
        y2.append(ya - apply(tau, yd, dyd, ddyd))
    return OutputState(tau, velocity, velocity.rate - gait.v_hip, tuple(actual), tuple(y2))


class HumanInspiredController:
    """u(q, v) of Ames (17) / Zhao (32), (34) for one domain.

    Args:
        domain_name: For error messages.
        actuation: ``full``, ``under`` or ``over`` (Zhao's counting).
        epsilon: Gain eps [1/s].
        y1_gain: k1 of the relative degree one row [1/s] (default 2 eps, Ames (17)).
    """

    def __init__(self, domain_name: str, actuation: str, epsilon: float, y1_gain: float | None = None) -> None:
        self.domain_name = domain_name
        self.uses_y1 = actuation in ("full", "over")
        self.epsilon = float(epsilon)
        self.y1_gain = 2.0 * self.epsilon if y1_gain is None else float(y1_gain)

    def rows(self, state: OutputState) -> tuple[list[Jet], np.ndarray]:
        """The jets whose second (y2) or first (y1) derivative is controlled, and the targets.

        Returns:
            (jets, target): the controlled derivative of each jet must equal ``target``.
        """
        jets, target = [], []
        if self.uses_y1:
            jets.append(state.velocity)
            target.append(-self.y1_gain * state.y1)
        eps = self.epsilon
        for y in state.y2:
            jets.append(y)
            target.append(-2.0 * eps * y.rate - eps * eps * y.value)
        return jets, np.asarray(target)

    def control(self, state: OutputState, dyn: AffineDynamics, kin: RobotKinematics | None = None,
                check: bool = False) -> np.ndarray:
        """The input u (m,) [N m] at a state with the given dynamics (``check``: test conditioning)."""
        jets, target = self.rows(state)
        if not jets:
            return np.zeros(dyn.A.shape[1])
        J = np.stack([j.J for j in jets])
        drift = np.array([j.drift for j in jets])
        decoupling = J @ dyn.A
        free = J @ dyn.a0 + drift
        return solve_decoupled(decoupling, target - free, self.domain_name, check)


def solve_decoupled(decoupling: np.ndarray, rhs: np.ndarray, domain: str, check: bool = False) -> np.ndarray:
    """Solve A_dec u = rhs; least-norm when over-actuated.

    Raises SingularDecouplingError where A_dec is singular, and with ``check`` also where its
    condition number exceeds MAX_CONDITION (an SVD, so done at recorded samples only).
    """
    rows, cols = decoupling.shape
    if rows > cols:
        raise SingularDecouplingError(domain, np.inf, hint=f"{rows} outputs but only {cols} actuators")
    if check:
        s = np.linalg.svd(decoupling, compute_uv=False)
        condition = s[0] / s[-1] if s[-1] > 0 else np.inf
        if condition > MAX_CONDITION:
            raise SingularDecouplingError(domain, condition)
    try:
        if rows == cols:
            u = np.linalg.solve(decoupling, rhs)
        else:
            u = np.linalg.lstsq(decoupling, rhs, rcond=None)[0]
    except np.linalg.LinAlgError:
        raise SingularDecouplingError(domain, np.inf) from None
    if not np.all(np.isfinite(u)):
        raise SingularDecouplingError(domain, np.inf)
    return u
