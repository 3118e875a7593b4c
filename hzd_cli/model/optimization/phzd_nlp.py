"""Ames Theorem 1 for a fully actuated gait as a :class:`~hzd_cli.model.optimization.sparse_nlp.SparseNLP`.

    min_x Cost_HD(x)  (Ames (11))  over x = (v_hip, alpha) (n,), subject to
    (C1) y2(vartheta) = 0, (C2) dy2(R vartheta) R P vartheta_dot = 0 [(C2') y1 after impact = 0],
    (C3) dh(vartheta) vartheta_dot <= -STRIKE_SPEED,  tau(vartheta) >= STRICT_MARGIN, tau(vartheta) <= t^H[K],

and the admissibility rows every walking gait meets: the impulse on the new stance foot is
compressive, the trailing foot lifts off, the swing foot stays above the ground at chosen
fractions of the step on PZ_alpha (reconstruction (43)); optionally a step length (a row)
and a speed (v_hip fixed by its bounds). No simulation: every row is closed form in x, and
its derivative exact (:mod:`hzd_cli.model.zero_dynamics.phzd_sensitivity`); the Jacobian is
dense (every row depends on every parameter through vartheta). Where (23) has no solution the
rows are NaN, which IPOPT treats as an evaluation error and backs off from.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import HzdError
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs, gait_terms
from hzd_cli.model.recent_values import recent_value
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints, PHZDPoint
from hzd_cli.model.zero_dynamics.phzd_sensitivity import (
    PHZDSensitivity,
    clearance_sensitivity,
    point_sensitivity,
)

#: Margin of the strict inequalities tau > 0 [s] and of the impact conditions [N s, m/s].
STRICT_MARGIN = 1e-3
#: Smallest descent speed of the swing foot at impact [m/s]: (C3) with a margin, so that
#: the guard is crossed transversally and event location is well conditioned.
STRIKE_SPEED = 0.05
#: Smallest swing-foot height at the clearance fractions [m].
MIN_CLEARANCE = 1e-4
#: Parameter vectors whose evaluations are kept (IPOPT returns to its last accepted point).
CACHE_SIZE = 8


@dataclass(frozen=True)
class PHZDTargets:
    """What the problem imposes beyond Theorem 1.

    Attributes:
        full_hzd: (C2') as well as (C2).
        max_step_time: Upper bound on tau(vartheta) [s].
        speed: Required v_hip [m/s] (fixed by the variable's bounds), or None.
        step_length: Required swing point ahead of the stance contact at impact [m], or None.
    """

    full_hzd: bool
    max_step_time: float
    speed: float | None = None
    step_length: float | None = None


@dataclass
class _Evaluation:
    """The point of x, its swing-foot heights and configurations, and (once asked) its derivatives."""

    gait: Gait
    point: PHZDPoint | None
    heights: np.ndarray
    configurations: list[np.ndarray]
    sensitivity: PHZDSensitivity | None = None


class PHZDNLP:
    """Theorem 1 as a SparseNLP, with swing-foot clearance at ``fractions`` of the step.

    Args:
        constraints: The closed-form PHZD constructions of the robot.
        data: The subject's human outputs (the cost (11)).
        template: A gait fixing the outputs and their walking functions.
        targets: Bounds and optional targets.
        fractions: Fractions of tau(vartheta) where the swing foot must clear the ground (K,).
        x0: Start (n,).
    """

    def __init__(self, constraints: PHZDConstraints, data: HumanOutputs, template: Gait, targets: PHZDTargets,
                 fractions: np.ndarray, x0: np.ndarray) -> None:
        self.phzd, self.data, self.template, self.targets = constraints, data, template, targets
        self.fractions = np.asarray(fractions, dtype=float)
        self.names = (template.velocity_output,) + template.outputs
        self.n = template.vector().size
        self.x0 = np.array(x0, dtype=float)
        self.lbx, self.ubx = np.full(self.n, -np.inf), np.full(self.n, np.inf)
        if targets.speed is not None:
            self.lbx[0] = self.ubx[0] = self.x0[0] = targets.speed
        self.row_names, lower, upper = self._rows()
        self.m = len(self.row_names)
        self.lbg, self.ubg = np.array(lower, dtype=float), np.array(upper, dtype=float)
        self._evaluations: OrderedDict[bytes, _Evaluation] = OrderedDict()
        self._guesses: list[np.ndarray] | None = None

    def _rows(self) -> tuple[list[str], list[float], list[float]]:
        """Names and bounds of the constraint rows, in the order of :meth:`constraints`."""
        outputs, t = self.template.outputs, self.targets
        names = [f"(C1) {o}" for o in outputs] + [f"(C2) {o}" for o in outputs]
        names += ["(C2') y1 after impact"] * int(t.full_hzd) + ["step length = target"] * int(t.step_length is not None)
        equal = len(names)
        target = [] if t.step_length is None else [t.step_length]
        lower = [0.0] * (equal - len(target)) + target
        upper = list(lower)
        names += ["(C3) swing foot strikes downward", "tau(vartheta) > 0", "tau(vartheta) <= max step time",
                  "impact impulse compressive", "trailing foot lifts off"]
        # tau in two rows: a bound below STRICT_MARGIN makes the problem infeasible, not ill-posed
        lower += [-np.inf, STRICT_MARGIN, -np.inf, STRICT_MARGIN, STRICT_MARGIN]
        upper += [-STRIKE_SPEED, np.inf, t.max_step_time, np.inf, np.inf]
        names += [f"swing foot above ground at {f:.0%} of the step" for f in self.fractions]
        lower += [MIN_CLEARANCE] * self.fractions.size
        upper += [np.inf] * self.fractions.size
        return names, lower, upper

    # -- evaluation ------------------------------------------------------------
    def evaluation(self, x: np.ndarray) -> _Evaluation:
        """The point of x and its heights (memoized for the last CACHE_SIZE vectors)."""
        return recent_value(self._evaluations, np.asarray(x, dtype=float).tobytes(), lambda: self._evaluate(x),
                            CACHE_SIZE)

    def _evaluate(self, x: np.ndarray) -> _Evaluation:
        """The point of x and its clearance heights, computed (NaN heights where either fails)."""
        gait = self.template.with_vector(x)
        point, heights, configurations = None, np.full(self.fractions.size, np.nan), []
        with np.errstate(all="ignore"):                # diverging trial points are rejected by value
            try:
                point = self.phzd.point(gait)
                if not np.all(np.isfinite(np.concatenate([point.c1, point.c2, [point.c3]]))):
                    point = None
                elif self.fractions.size:
                    heights, configurations = self.phzd.swing_clearance(gait, point, self.fractions,
                                                                               self._guesses)
                    self._guesses = configurations
            except (HzdError, np.linalg.LinAlgError, ArithmeticError):
                point, self._guesses = None, None     # no guard configuration, or no reconstruction (43)
        return _Evaluation(gait, point, heights, configurations)

    def point(self, x: np.ndarray) -> PHZDPoint | None:
        """The PHZD point of x, or None where (23) or the reconstruction (43) has no solution."""
        return self.evaluation(x).point

    # -- the SparseNLP protocol --------------------------------------------------
    def objective(self, x: np.ndarray) -> float:
        """Cost_HD(x), Ames (11); inf where a trial point overflows the walking functions."""
        with np.errstate(all="ignore"):                # rejected by value, like the rows
            return self.data.cost(*gait_terms(self.template.with_vector(x)))

    def gradient(self, x: np.ndarray) -> np.ndarray:
        """dCost_HD/dx (n,), closed form."""
        functions, params = gait_terms(self.template.with_vector(x))
        with np.errstate(all="ignore"):
            return np.concatenate([self.data.cost_gradient(n, functions[n], params[n]) for n in self.names])

    def constraints(self, x: np.ndarray) -> np.ndarray:
        """The rows of :attr:`row_names` (m,); NaN where x has no PHZD point."""
        e = self.evaluation(x)
        p = e.point
        if p is None:
            return np.full(self.m, np.nan)
        rows = [p.c1, p.c2, [p.c2_full] if self.targets.full_hzd else []]
        if self.targets.step_length is not None:
            rows.append([self.phzd.step_length(p.q_minus)])
        rows.append([p.c3, p.tau_end, p.tau_end, p.impact.normal_impulse(p.impact_contact), self._trailing_lift(p)])
        return np.concatenate(rows + [e.heights])

    def _trailing_lift(self, p: PHZDPoint) -> float:
        """Vertical velocity of the swing point after the reset [m/s] (> 0: it lifts off)."""
        guard_point = self.phzd.domain.spec.guard[1]
        return RobotKinematics(self.phzd.robot, p.q_plus, p.v_plus).point(guard_point)[1].rate

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        """Dense: every row depends on every parameter through vartheta(x)."""
        rows, cols = np.indices((self.m, self.n))
        return rows.ravel(), cols.ravel()

    def jacobian_values(self, x: np.ndarray) -> np.ndarray:
        """d rows/dx, row-major (m n,)."""
        e = self.evaluation(x)
        if e.point is None:
            return np.full(self.m * self.n, np.nan)
        with np.errstate(all="ignore"):                # rejected by value, like the rows
            if e.sensitivity is None:
                e.sensitivity = point_sensitivity(self.phzd, e.gait, e.point)
            s = e.sensitivity
            rows = [s.c1, s.c2, [s.c2_full] if self.targets.full_hzd else np.zeros((0, self.n))]
            if self.targets.step_length is not None:
                rows.append([s.step_length])
            rows.append([s.c3, s.tau_end, s.tau_end, s.normal_impulse, s.trailing_lift])
            if self.fractions.size:
                rows.append(clearance_sensitivity(self.phzd, e.gait, e.point, s, self.fractions, e.configurations))
            return np.vstack(rows).ravel()

    # -- violations --------------------------------------------------------------
    def violations(self, x: np.ndarray) -> dict[str, float]:
        """Named violations of the rows and the speed bound at x (only those violated by more than 1e-9)."""
        if self.point(x) is None:
            return {"(23) configuration on the guard exists": float("inf")}
        g = self.constraints(x)
        amount = np.maximum(np.maximum(self.lbg - g, g - self.ubg), 0.0)
        found = {name: float(v) for name, v in zip(self.row_names, amount) if v > 1e-9}
        if self.targets.speed is not None and abs(x[0] - self.targets.speed) > 1e-9:
            found["v_hip = target speed"] = float(abs(x[0] - self.targets.speed))
        return found

    def violation(self, x: np.ndarray) -> float:
        """Largest violation at x (inf where x has no PHZD point)."""
        if self.point(x) is None:
            return float("inf")
        return max(self.violations(x).values(), default=0.0)
