"""States on a domain's partial zero dynamics surface PZ_v, Zhao (39), (41)-(43), (60)-(61).

A point (q, v) of domain v lies on PZ_v when the domain's holonomic constraints hold
(loop closures; the first contact at the origin, every further contact on the ground)
and its relative degree two outputs vanish, y2_v(q) = 0, d y2_v(q) v = 0. What fixes
the remaining coordinates is the caller's choice, one equation each:

* ``hip``: the velocity-modulating output xi_1 = y_sa(q) (Zhao (41), the extra parameter
  alpha_phip of Appendix A), and ``speed``: xi_2 = d y_sa/dt (v_hip on PZ, (42));
* ``on_guard``: the domain's guard height h_v(q) = 0 (the point of S_e, Appendix A/B);
* ``fixed`` / ``fixed_rates``: coordinates of q and v set to values (the zero-dynamics
  coordinates theta_z^-, theta_z_dot^- of Appendix B (60)-(61)).

With as many equations as coordinates, q comes from Newton's method (the reconstruction
Psi of (43) for nonlinear outputs) and v from the linear system Phi of (43) / (61).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InfeasibleError, SingularDecouplingError
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import RobotKinematics

NEWTON_TOL = 1e-11
NEWTON_ITERATIONS = 50
#: Largest Newton step in any coordinate [rad or m]: keeps Newton on the guess's branch.
MAX_NEWTON_STEP = 0.3


@dataclass(frozen=True)
class SurfaceConditions:
    """The equations beyond the constraints and y2 = 0 that fix a point of PZ_v.

    Attributes:
        hip: Value of y_sa(q) [m], or None.
        speed: Value of d y_sa/dt [m/s], or None.
        on_guard: Whether the domain's guard height must vanish.
        fixed: Coordinate index -> value of q.
        fixed_rates: Coordinate index -> value of v.
        contact_x: Contact role -> its world x [m], for contacts after the first (whose x is
            otherwise free: fixed by the guard, or by where the foot landed).
    """

    hip: float | None = None
    speed: float | None = None
    on_guard: bool = False
    fixed: tuple[tuple[int, float], ...] = ()
    fixed_rates: tuple[tuple[int, float], ...] = ()
    contact_x: tuple[tuple[str, float], ...] = ()


class SurfacePoints:
    """Points of PZ_v for the domains of one hybrid system."""

    def __init__(self, system: HybridSystem) -> None:
        self.system = system
        self.robot = system.robot

    def _position_rows(self, kin: RobotKinematics, i: int,
                       contact_x: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
        """Closures, the first contact's components and the non-x components of the others
        (and the x of those in ``contact_x``)."""
        contacts = self.system.domains[i].contacts
        J, _, pos, rows = contact_constraints(kin, contacts)
        pos = pos.copy()
        keep = list(range(self.robot.closure_matrix.shape[0]))
        for k, role in enumerate(contacts):
            components = CONTACT_TYPES[self.robot.description.contacts[role].type]
            start = rows[role].start
            for c, name in enumerate(components):
                if name == "x" and k > 0 and role in contact_x:
                    pos[start + c] -= contact_x[role]
                if k == 0 or name != "x" or role in contact_x:
                    keep.append(start + c)
        return pos[keep], J[keep]

    def configuration(self, i: int, gait: Gait, tau_start: float, cond: SurfaceConditions,
                      q_guess: np.ndarray) -> np.ndarray:
        """q on PZ_i by Newton from q_guess (raises InfeasibleError naming the domain)."""
        domain = self.system.domains[i]
        names = gait.outputs_of(i)
        zero = np.zeros(self.robot.nv)
        q = np.array(q_guess, dtype=float)
        residual = None
        # with xi_1 fixed, tau = (hip - tau_start) / v_hip is a constant: y_d is evaluated once
        targets = None if cond.hip is None else [gait.desired(n, (cond.hip - tau_start) / gait.v_hip)[0] for n in names]
        for _ in range(NEWTON_ITERATIONS):
            kin = RobotKinematics(self.robot, q, zero)
            pos, J = self._position_rows(kin, i, dict(cond.contact_x))
            if targets is None:
                state = output_state(kin, gait, names, tau_start)
                velocity, y2 = state.velocity, state.y2
            else:
                velocity, y2 = output(gait.velocity_output)(kin), [output(n)(kin) - t for n, t in zip(names, targets)]
            res, jac = [pos, [y.value for y in y2]], [J, *[y.J[None, :] for y in y2]]
            if cond.hip is not None:
                res.append([velocity.value - cond.hip])
                jac.append(velocity.J[None, :])
            if cond.on_guard:
                h = kin.point(domain.spec.guard[1])[1]
                res.append([h.value])
                jac.append(h.J[None, :])
            for j, value in cond.fixed:
                res.append([q[j] - value])
                jac.append(np.eye(1, self.robot.nv, j))
            residual, jacobian = np.concatenate(res), np.vstack(jac)
            if jacobian.shape[0] != jacobian.shape[1]:
                raise SingularDecouplingError(domain.name, np.inf, hint=(
                    f"{jacobian.shape[0]} equations fix the {jacobian.shape[1]} coordinates of a point on the "
                    "zero dynamics surface: the domain's outputs do not match its degrees of freedom"))
            if np.max(np.abs(residual)) < NEWTON_TOL:
                return q
            step = np.linalg.lstsq(jacobian, -residual, rcond=None)[0]
            q = q + step * min(1.0, MAX_NEWTON_STEP / max(np.max(np.abs(step)), 1e-300))
        raise InfeasibleError(f"no configuration on the zero dynamics surface of domain '{domain.name}' meets the "
                              f"conditions (residual {np.max(np.abs(residual)):.2e})", domain=domain.name)

    def velocity(self, i: int, gait: Gait, tau_start: float, q: np.ndarray, cond: SurfaceConditions) -> np.ndarray:
        """v on PZ_i at q: Phi of Zhao (43), or (61) with fixed zero-dynamics rates."""
        domain = self.system.domains[i]
        kin = RobotKinematics(self.robot, q, np.zeros(self.robot.nv))
        J, _, _, _ = contact_constraints(kin, domain.contacts)
        state = output_state(kin, gait, gait.outputs_of(i), tau_start)
        rows, rhs = [J, *[y.J[None, :] for y in state.y2]], [np.zeros(J.shape[0]), np.zeros(len(state.y2))]
        if cond.speed is not None:
            rows.append(state.velocity.J[None, :])
            rhs.append([cond.speed])
        for j, value in cond.fixed_rates:
            rows.append(np.eye(1, self.robot.nv, j))
            rhs.append([value])
        Y, b = np.vstack(rows), np.concatenate(rhs)
        if Y.shape[0] != Y.shape[1]:
            raise SingularDecouplingError(domain.name, np.inf, hint=(
                f"{Y.shape[0] - J.shape[0]} outputs and conditions for {Y.shape[1] - J.shape[0]} degrees of "
                "freedom: use one output per degree of freedom"))
        singular = np.linalg.svd(Y, compute_uv=False)
        if singular[-1] <= 1e-10 * singular[0]:
            raise SingularDecouplingError(domain.name, singular[0] / max(singular[-1], 1e-300))
        return np.linalg.solve(Y, b)

    def point(self, i: int, gait: Gait, tau_start: float, cond: SurfaceConditions,
              q_guess: np.ndarray) -> np.ndarray:
        """The state x = (q, v) on PZ_i, shape (2 nv,)."""
        q = self.configuration(i, gait, tau_start, cond, q_guess)
        return np.concatenate([q, self.velocity(i, gait, tau_start, q, cond)])

    def seed(self, contact: str) -> np.ndarray:
        """The robot's guard seed with a contact's point moved to the origin."""
        robot = self.robot
        q = robot.configuration(robot.description.guard_seed)
        x, z = robot.point_position(q, robot.description.contacts[contact].point)
        q[robot.coordinate_index("base_x")] -= x
        q[robot.coordinate_index("base_z")] -= z
        return q


def velocity_output_value(robot, gait: Gait, q: np.ndarray) -> float:
    """y_sa(q) [m]."""
    return output(gait.velocity_output)(RobotKinematics(robot, q, np.zeros(robot.nv))).value
