"""Partial hybrid zero dynamics constraints in closed form, Ames Sect. 5 (Theorem 1).

For a single-domain cycle and a gait alpha:

* (23) vartheta(alpha): the configuration on the guard with y2(R vartheta) = 0, i.e. the
  post-impact configuration R vartheta starts the step on the outputs (tau = 0), with
  the stance contacts at the origin and h(vartheta) = 0; solved by Newton from the
  robot's ``guard_seed`` (the "reasonable" branch);
* (24)-(26) vartheta_dot(alpha): the velocity on the full zero dynamics surface Z_alpha,
  [J_contacts; d y_sa; d y2(vartheta)] vartheta_dot = [0; v_hip; 0], with d y2 including
  the dependence of y_d on tau;
* (C1) y2(vartheta) = 0, (C2) d y2(R vartheta) R P(vartheta) vartheta_dot = 0,
  (C3) dh(vartheta) vartheta_dot < 0, and for full HZD (C2') additionally
  d y_sa(R vartheta) R P vartheta_dot = v_hip; P is the impact map (4).

Nothing here integrates the dynamics: the constraints are closed form in alpha.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InfeasibleError
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.dynamics.impact import ImpactResult
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints

NEWTON_TOL = 1e-12
NEWTON_ITERATIONS = 40
#: Largest Newton step in any coordinate [rad or m]: keeps Newton on the seed's branch.
MAX_NEWTON_STEP = 0.3
#: Largest change of any coordinate between neighbouring configurations of a sweep along tau [rad or m].
#: A solution from another gait's configuration that jumps further is taken to be on another branch
#: of (43) (a leg turned by pi solves a slope output too) and is solved again from its neighbour.
BRANCH_JUMP = 1.0


@dataclass
class PHZDPoint:
    """The point (vartheta, vartheta_dot) of Theorem 1 and its constraint values.

    Attributes:
        q_minus, v_minus: Pre-impact state on the guard, (nq,), (nv,).
        q_plus, v_plus: Post-impact state after the reset (impact and relabelling).
        tau_end: tau(vartheta), the step duration on Z_alpha [s].
        tau_start: y_sa(R vartheta), the offset of tau (Ames (15)) [m].
        c1: (C1) residuals, y2(vartheta).
        c2: (C2) residuals, d y2(R vartheta) R P vartheta_dot.
        c2_full: y1 after impact, d y_sa(R vartheta) R P vartheta_dot - v_hip ((C2') row 1).
        c3: (C3) value dh(vartheta) vartheta_dot [m/s] (must be < 0).
        impact: The impact at the reset.
    """

    q_minus: np.ndarray
    v_minus: np.ndarray
    q_plus: np.ndarray
    v_plus: np.ndarray
    tau_end: float
    tau_start: float
    c1: np.ndarray
    c2: np.ndarray
    c2_full: float
    c3: float
    impact: ImpactResult

    @property
    def impact_contact(self) -> str:
        """The contact the impact establishes (named before relabelling)."""
        return next(iter(self.impact.rows))

    @property
    def x_minus(self) -> np.ndarray:
        return np.concatenate([self.q_minus, self.v_minus])


class PHZDConstraints:
    """Theorem 1's constructions for one robot, domain cycle (of length one) and output set."""

    def __init__(self, system: HybridSystem) -> None:
        if len(system) != 1:
            raise ValueError("Theorem 1 is stated for a single-domain cycle")
        self.system = system
        self.robot = system.robot
        self.domain = system.domains[0]
        self.points = SurfacePoints(system)
        self._cache: dict[tuple, np.ndarray] = {}

    # -- (23) -----------------------------------------------------------------
    def seed(self) -> np.ndarray:
        """The guard seed with the stance contacts moved to the origin."""
        return self.points.seed(self.domain.contacts[0])

    def guard_configuration(self, gait: Gait) -> np.ndarray:
        """vartheta(alpha) of (23) by Newton's method; cached on the outputs' initial values."""
        names = gait.outputs
        targets = np.array([gait.desired(n, 0.0)[0] for n in names])
        key = (gait.velocity_output, names, tuple(np.round(targets, 15)))
        if key in self._cache:
            return self._cache[key].copy()
        q = self._cache.get("last", self.seed()).copy()
        for _ in range(NEWTON_ITERATIONS):
            residual, jacobian = self._ik_system(q, names, targets)
            step = np.linalg.lstsq(jacobian, -residual, rcond=None)[0]
            q = q + step * min(1.0, MAX_NEWTON_STEP / max(np.max(np.abs(step)), 1e-300))
            if np.max(np.abs(step)) < NEWTON_TOL and np.max(np.abs(residual)) < 1e-10:
                break
        q = self.robot.wrap(q)
        residual, _ = self._ik_system(q, names, targets)
        if not np.max(np.abs(residual)) < 1e-9:
            raise InfeasibleError("no configuration on the guard satisfies (23) for these parameters "
                                  f"(residual {np.max(np.abs(residual)):.2e})", domain=self.domain.name)
        self._cache[key] = q.copy()
        self._cache["last"] = q.copy()
        return q

    def _ik_system(self, q: np.ndarray, names: tuple[str, ...], targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        robot = self.robot
        R = robot.relabel
        zero = np.zeros(robot.nv)
        kin = RobotKinematics(robot, q, zero)
        kin_r = RobotKinematics(robot, R @ q, zero)
        J_c, _, pos, _ = contact_constraints(kin, self.domain.contacts)
        outs = [output(n)(kin_r) for n in names]
        h = kin.point(self.domain.spec.guard[1])[1]
        residual = np.concatenate([pos, [o.value for o in outs] - targets, [h.value]])
        jacobian = np.vstack([J_c, np.stack([o.J @ R for o in outs]), h.J[None, :]])
        return residual, jacobian

    def step_length(self, q: np.ndarray) -> float:
        """The guard's point ahead of the stance contact at configuration q [m] (the step length at impact)."""
        swing = self.robot.point_position(q, self.domain.spec.guard[1])[0]
        stance = self.robot.point_position(q, self.robot.description.contacts[self.domain.contacts[0]].point)[0]
        return float(swing - stance)

    # -- (43): the configuration on PZ_alpha at a time tau ------------------------
    def configuration_at(self, gait: Gait, tau: float, tau_start: float, q_guess: np.ndarray) -> np.ndarray:
        """q on the partial zero dynamics surface at time tau [s] (Zhao (43), solved by Newton).

        Solves contacts(q) = 0, y_sa(q) - tau_start = v_hip tau (the definition (15) of tau) and
        y_a2(q) = y_d2(tau), starting from q_guess (e.g. the solution at a nearby tau).
        """
        cond = SurfaceConditions(hip=tau_start + gait.v_hip * tau)
        return self.points.configuration(0, gait, tau_start, cond, q_guess)

    def configuration_along(self, gait: Gait, tau: float, tau_start: float, previous: np.ndarray,
                            guess: np.ndarray | None = None) -> np.ndarray:
        """:meth:`configuration_at` for a sweep along tau: from ``guess`` (another gait's solution at this
        tau, which saves Newton iterations) if its solution continues ``previous`` (the sweep's
        configuration before, (nq,)) to within :data:`BRANCH_JUMP`, else from ``previous``. Without the
        check a guess from a trial point can carry a sweep onto another branch for good, and the
        values then depend on the evaluations before (docs/limits.md)."""
        if guess is not None:
            try:
                q = self.configuration_at(gait, tau, tau_start, guess)
                if np.max(np.abs(q - previous)) <= BRANCH_JUMP:
                    return q
            except InfeasibleError:
                pass
        return self.configuration_at(gait, tau, tau_start, previous)

    def swing_clearance(self, gait: Gait, point: "PHZDPoint", fractions: np.ndarray,
                        guesses: list[np.ndarray] | None = None) -> tuple[np.ndarray, list[np.ndarray]]:
        """Height [m] of the guard's point at tau = f tau(vartheta) along PZ_alpha, for each fraction f.

        Returns the heights and the configurations, which serve as ``guesses`` of a later call
        at nearby parameters (Newton then needs one or two iterations).
        """
        tau_start = point.tau_start
        heights, configurations, q = [], [], point.q_plus.copy()
        for k, f in enumerate(fractions):
            q = self.configuration_along(gait, float(f) * point.tau_end, tau_start, q,
                                         guesses[k] if guesses is not None else None)
            configurations.append(q)
            heights.append(self.robot.point_position(q, self.domain.spec.guard[1])[1])
        return np.asarray(heights), configurations

    # -- (24)-(26) ------------------------------------------------------------
    def zero_dynamics_velocity(self, q: np.ndarray, gait: Gait, tau_start: float, speed: float) -> np.ndarray:
        """The velocity on Z_alpha at q with d y_sa / dt = speed (26)."""
        return self.points.velocity(0, gait, tau_start, q, SurfaceConditions(speed=speed))

    # -- Theorem 1 ------------------------------------------------------------
    def point(self, gait: Gait) -> PHZDPoint:
        """(vartheta, vartheta_dot), the reset and the values of (C1)-(C3), (C2')."""
        robot = self.robot
        q_minus = self.guard_configuration(gait)
        q_plus = robot.relabel @ q_minus
        tau_start = output(gait.velocity_output)(RobotKinematics(robot, q_plus, np.zeros(robot.nv))).value
        v_minus = self.zero_dynamics_velocity(q_minus, gait, tau_start, gait.v_hip)
        kin_minus = RobotKinematics(robot, q_minus, v_minus)
        before = output_state(kin_minus, gait, gait.outputs, tau_start)
        q_new, v_new, impact = self.system.reset(0, q_minus, v_minus)
        after = output_state(RobotKinematics(robot, q_new, v_new), gait, gait.outputs, tau_start)
        c3 = kin_minus.point(self.domain.spec.guard[1])[1].rate
        return PHZDPoint(q_minus, v_minus, q_new, v_new, before.tau.value, tau_start,
                         np.array([y.value for y in before.y2]), np.array([y.rate for y in after.y2]),
                         after.velocity.rate - gait.v_hip, c3, impact)
