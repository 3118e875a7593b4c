"""The PHZD-constrained human-data fit of Ames Theorem 1 (27) / Jiang (10).

    min_alpha Cost_HD(alpha)  s.t.  (C1) y2(vartheta) = 0,  (C2) dy2(R vartheta) R P vartheta_dot = 0,
                                    (C3) dh(vartheta) vartheta_dot < 0,  0 < tau(vartheta) <= t^H[K],

with (C2') instead of (C2) for full HZD. Admissibility conditions that any walking gait
meets are added: the impulse on the new stance foot is compressive, the trailing foot
leaves the ground, the swing foot strikes with a downward speed of at least
STRIKE_SPEED and stays above the ground along the step (sampled on PZ_alpha with the
reconstruction (43), Zhao RC9's clearance without the quadratic profile; imposed only
where the solution without it scuffs). Solved by SLSQP
from the unconstrained fit and seeded perturbations of it (multi-start; the same seed
gives the same result), each run stopped once it no longer improves on its best feasible
iterate (:mod:`hzd_cli.model.optimization.feasible_stall`); the cost gradient is analytic and
the constraint Jacobians exact (phzd_sensitivity, restricted_map_sensitivity; no simulation).
SLSQP works in :mod:`~hzd_cli.model.optimization.damped_limit`'s variables, in which the walking
functions' critically damped limit, where the under-actuated optimum lies, is a finite point, with
the functions' rates bounded (:mod:`~hzd_cli.model.optimization.walking_rates`, MAX_RATE).
"""

from __future__ import annotations

import logging
import time
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import Bounds, minimize

from hzd_cli.errors import HzdError, InfeasibleError
from hzd_cli.model.optimization.damped_limit import DampedLimitVariables
from hzd_cli.model.optimization.feasible_stall import FeasibleStall
from hzd_cli.model.optimization.phzd_nlp import MIN_CLEARANCE, STRICT_MARGIN, STRIKE_SPEED
from hzd_cli.model.optimization.walking_rates import rate_bounds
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

log = logging.getLogger(__name__)

#: Fractions of the step at which the swing foot must be above the ground (no scuffing:
#: the guard must not be reached before the end of the step); the solution is then
#: checked on DENSE_FRACTIONS and re-solved with those where it scuffs between samples.
CLEARANCE_FRACTIONS = np.array([0.2, 0.4, 0.6, 0.8])
#: 1 % apart (also the fully actuated search's): 5 % apart a foot can pass through the ground between two
#: of them (docs/limits.md).
DENSE_FRACTIONS = np.linspace(0.1, 0.95, 86)
#: Peak [m] of the parabola 4 f (1 - f) under which the swing foot may not pass at fraction f of the step
#: (the idea of Zhao's h_quad, RC9-10): MIN_CLEARANCE alone lets a design graze the ground mid-step, which a
#: compliant contact then touches (docs/limits.md).
MID_STEP_CLEARANCE = 5e-3
#: Constraint value returned where (23) has no solution, so SLSQP backs off.
INFEASIBLE_VALUE = 1.0
#: Largest |rate| of a damped walking function (walking_rates.py) [rad/s, 1/s]: about twice the fastest of
#: the shipped subjects' CWF fits (a2 up to 17.1 rad/s); the measurements behind it: docs/limits.md.
MAX_RATE = 30.0
#: Parameter vectors whose PHZD points, clearances and derivatives are kept (SLSQP evaluates the values and
#: the Jacobians of the equalities and inequalities at the same points).
CACHE_SIZE = 64


def clearance_floor(fractions: np.ndarray) -> np.ndarray:
    """The smallest swing-foot height [m] at each fraction of the step: MIN_CLEARANCE, or the parabola
    MID_STEP_CLEARANCE 4 f (1 - f) where that is higher."""
    return np.maximum(MIN_CLEARANCE, MID_STEP_CLEARANCE * 4.0 * fractions * (1.0 - fractions))


@dataclass
class OptimizationResult:
    """Outcome of the PHZD optimization.

    Attributes:
        gait: alpha*.
        point: (vartheta, vartheta_dot) of alpha* and its constraint values.
        cost: Cost_HD(alpha*) (Ames (11)).
        output_costs: Per output cost term.
        correlations: Per output correlation with the human data.
        success: SLSQP reported convergence and the constraints hold to tolerance.
        message: Solver message of the best start.
        starts: Number of starts run; iterations: SLSQP iterations of the best one.
        seconds: Wall-clock time [s].
        history: Per start: (cost, max equality violation, success).
    """

    gait: Gait
    point: PHZDPoint
    cost: float
    output_costs: dict[str, float]
    correlations: dict[str, float]
    success: bool
    message: str
    starts: int
    iterations: int
    seconds: float
    history: list[tuple[float, float, bool]] = field(default_factory=list)


class PHZDProblem:
    """Theorem 1 for one robot, output combination and subject.

    Args:
        constraints: The closed-form PHZD constructions of the robot.
        data: The subject's human outputs (for the cost and t^H[K]).
        template: A gait fixing the outputs and their walking functions.
        full_hzd: Use (C2') instead of (C2).
        periodicity: For under-actuated gaits, the zero-dynamics periodicity (an extra
            equality, ``residual``, and ``n_inequalities`` more inequalities, with their derivatives
            ``residual_jacobian`` and ``inequality_jacobian``), or None.
        max_step_time: Upper bound on tau(vartheta) [s] (default t^H[K], the human step).
        speed: Required hip velocity v_hip [m/s] (an equality), or None.
        step_length: Required distance of the swing foot ahead of the stance foot at impact [m], or None.
    """

    def __init__(self, constraints: PHZDConstraints, data: HumanOutputs, template: Gait, full_hzd: bool = False,
                 periodicity=None, max_step_time: float | None = None, speed: float | None = None,
                 step_length: float | None = None):
        self.max_step_time = data.duration if max_step_time is None else float(max_step_time)
        self.speed = speed
        self.step_length = step_length
        self.fractions = DENSE_FRACTIONS
        self.constraints = constraints
        self.data = data
        self.template = template
        self.full_hzd = full_hzd
        self.periodicity = periodicity
        self.names = (template.velocity_output,) + template.outputs
        self._points: OrderedDict[bytes, PHZDPoint | None] = OrderedDict()
        self._sensitivities: OrderedDict[bytes, PHZDSensitivity] = OrderedDict()
        self._clearances: OrderedDict[bytes, tuple[np.ndarray, list[np.ndarray]] | None] = OrderedDict()
        self._clearance_guess: list[np.ndarray] | None = None

    # -- pieces -----------------------------------------------------------------
    def gait(self, x: np.ndarray) -> Gait:
        return self.template.with_vector(x)

    def point(self, x: np.ndarray) -> PHZDPoint | None:
        """The PHZD point of x, or None where (23) has no solution.

        Memoized for the last CACHE_SIZE parameter vectors: SLSQP evaluates the equalities and
        the inequalities (and their Jacobians) at the same points.
        """
        return recent_value(self._points, x.tobytes(), lambda: self._new_point(x), CACHE_SIZE)

    def _new_point(self, x: np.ndarray) -> PHZDPoint | None:
        try:
            point = self.constraints.point(self.gait(x))
            if not np.all(np.isfinite(np.concatenate([point.c1, point.c2, [point.c3]]))):
                point = None
        except (HzdError, np.linalg.LinAlgError, ArithmeticError):
            point = None                   # diverging trial parameters: exp overflows, singular systems
        return point

    def sensitivity(self, x: np.ndarray, p: PHZDPoint) -> PHZDSensitivity:
        """d/dx of the quantities of p = point(x) (memoized like the point)."""
        return recent_value(self._sensitivities, x.tobytes(),
                            lambda: point_sensitivity(self.constraints, self.gait(x), p), CACHE_SIZE)

    def clearance(self, x: np.ndarray, p: PHZDPoint) -> tuple[np.ndarray, list[np.ndarray]] | None:
        """The swing point's heights at ``fractions`` of the step on PZ_alpha and the configurations there, or None
        where the reconstruction (43) fails; memoized on x and the fractions, warm-started from the last solve."""
        def solve():
            try:
                heights, self._clearance_guess = self.constraints.swing_clearance(
                    self.gait(x), p, self.fractions, self._clearance_guess)
                return heights, self._clearance_guess
            except (HzdError, np.linalg.LinAlgError, ArithmeticError):
                self._clearance_guess = None
                return None
        return recent_value(self._clearances, x.tobytes() + self.fractions.tobytes(), solve, CACHE_SIZE)

    def cost(self, x: np.ndarray) -> float:
        g = self.gait(x)
        return self.data.cost(*gait_terms(g))

    def cost_gradient(self, x: np.ndarray) -> np.ndarray:
        g = self.gait(x)
        functions, params = gait_terms(g)
        parts = [self.data.cost_gradient(n, functions[n], params[n]) for n in self.names]
        return np.concatenate(parts)

    def equalities(self, x: np.ndarray) -> np.ndarray:
        """(C1), (C2) [and (C2')] residuals, and the zero-dynamics periodicity if under-actuated."""
        p = self.point(x)
        n = len(self.template.outputs)
        extra = int(self.full_hzd) + int(self.periodicity is not None)
        targets = [] if self.speed is None else [x[0] - self.speed]
        if p is None:
            return np.concatenate([np.full(2 * n + extra + int(self.step_length is not None), INFEASIBLE_VALUE),
                                   targets])
        if self.step_length is not None:
            targets.append(self.constraints.step_length(p.q_minus) - self.step_length)
        rows = [p.c1, p.c2] + ([[p.c2_full]] if self.full_hzd else [])
        if self.periodicity is not None:
            try:
                rows.append([self.periodicity.residual(self.gait(x), p)])
            except (HzdError, np.linalg.LinAlgError, ArithmeticError):
                rows.append([INFEASIBLE_VALUE])
        return np.concatenate(rows + [targets])

    def inequalities(self, x: np.ndarray) -> np.ndarray:
        """Non-negative where feasible: -(C3), tau, t_K - tau, normal impulse, trailing-foot lift speed,
        swing-foot clearance along the step."""
        p = self.point(x)
        n = 5 + self.fractions.size + (self.periodicity.n_inequalities if self.periodicity else 0)
        if p is None:
            return np.full(n, -INFEASIBLE_VALUE)
        found = self.clearance(x, p)
        floor = clearance_floor(self.fractions)
        clearance = np.full(self.fractions.size, -INFEASIBLE_VALUE) if found is None else found[0] - floor
        extra = self._periodicity_inequalities(x, p)
        return np.concatenate([[-p.c3 - STRIKE_SPEED, p.tau_end - STRICT_MARGIN, self.max_step_time - p.tau_end,
                                p.impact.normal_impulse(p.impact_contact) - STRICT_MARGIN,
                                self._trailing_lift(p) - STRICT_MARGIN], clearance, extra])

    def equality_jacobian(self, x: np.ndarray) -> np.ndarray:
        """d equalities/dx (rows, n), exact; zero rows where the values are the constant INFEASIBLE_VALUE."""
        p, n = self.point(x), x.size
        if p is None:
            rows = np.zeros((self.equalities(x).size, n))
            if self.speed is not None:
                rows[-1, 0] = 1.0
            return rows
        s = self.sensitivity(x, p)
        rows = [s.c1, s.c2] + ([s.c2_full[None, :]] if self.full_hzd else [])
        if self.periodicity is not None:
            rows.append(self._periodicity_rows(x, p, s, self.periodicity.residual_jacobian, 1))
        if self.speed is not None:
            rows.append(np.eye(1, n, 0))
        if self.step_length is not None:
            rows.append(s.step_length[None, :])
        return np.vstack(rows)

    def inequality_jacobian(self, x: np.ndarray) -> np.ndarray:
        """d inequalities/dx (rows, n), exact; zero rows where the values are the constant -INFEASIBLE_VALUE."""
        p, n = self.point(x), x.size
        if p is None:
            return np.zeros((self.inequalities(x).size, n))
        s = self.sensitivity(x, p)
        found = self.clearance(x, p)
        clearance = np.zeros((self.fractions.size, n)) if found is None or not self.fractions.size else \
            clearance_sensitivity(self.constraints, self.gait(x), p, s, self.fractions, found[1])
        rows = [np.stack([-s.c3, s.tau_end, -s.tau_end, s.normal_impulse, s.trailing_lift]), clearance]
        if self.periodicity is not None:
            rows.append(self._periodicity_rows(x, p, s, self.periodicity.inequality_jacobian,
                                               self.periodicity.n_inequalities))
        return np.vstack(rows)

    def _periodicity_rows(self, x: np.ndarray, p: PHZDPoint, s: PHZDSensitivity, rows, count: int) -> np.ndarray:
        """The periodicity's derivative rows (count, n), zero where its values are the constant of a failure."""
        try:
            return np.reshape(rows(self.gait(x), p, s), (count, x.size))
        except (HzdError, np.linalg.LinAlgError, ArithmeticError):
            return np.zeros((count, x.size))

    def _periodicity_inequalities(self, x: np.ndarray, p: PHZDPoint) -> np.ndarray:
        if self.periodicity is None:
            return np.zeros(0)
        try:
            return self.periodicity.inequalities(self.gait(x), p)
        except (HzdError, np.linalg.LinAlgError, ArithmeticError):
            return np.full(self.periodicity.n_inequalities, -INFEASIBLE_VALUE)

    def _trailing_lift(self, p: PHZDPoint) -> float:
        """Vertical velocity of the swing point after the reset [m/s] (> 0: it lifts off)."""
        robot = self.constraints.robot
        guard_point = self.constraints.domain.spec.guard[1]
        return RobotKinematics(robot, p.q_plus, p.v_plus).point(guard_point)[1].rate

    def _reporter(self, index: int, total: int):
        """SLSQP callback printing start, iteration, cost and constraint violation (on a terminal)."""
        count = [0]

        def report(xk: np.ndarray) -> None:
            count[0] += 1
            if count[0] % 5 == 0:
                log.info(f"optimize: start {index + 1}/{total}, iteration {count[0]}, cost {self.cost(xk):.4f}, "
                         f"constraint violation {self.violation(xk):.2e}")
        return report

    # -- solve ----------------------------------------------------------------
    def solve(self, start: Gait, *, starts: int = 4, seed: int = 0, spread: float = 0.05,
              max_iterations: int = 200, tolerance: float = 1e-9) -> OptimizationResult:
        """Multi-start SLSQP. Swing-foot clearance is checked on DENSE_FRACTIONS after each solve
        and, where violated, imposed at CLEARANCE_FRACTIONS, then at DENSE_FRACTIONS, and re-solved
        (most gaits clear the ground without it, and the cheaper problem is solved first). Likewise an
        under-actuated solution whose step lasts longer than the periodicity's bound is re-solved with that
        row (:class:`ClosedFormPeriodicity` ``time_row``)."""
        t0 = time.perf_counter()
        result = None
        if self.periodicity is not None:
            self.periodicity.time_row = False         # each solve starts without it, whatever one before posed
        for fractions in (np.empty(0), CLEARANCE_FRACTIONS, DENSE_FRACTIONS):
            self.fractions, self._clearance_guess = fractions, None
            result = self._solve(start if result is None else result.gait, starts if result is None else 1,
                                 seed, spread, max_iterations, tolerance)
            self.fractions, self._clearance_guess = DENSE_FRACTIONS, None
            if self.violation(result.gait.vector()) <= tolerance:
                break
        if self.periodicity is not None and self.periodicity.too_slow(result.gait, result.point):
            self.periodicity.time_row = True
            result = self._solve(result.gait, 1, seed, spread, max_iterations, tolerance)
        result.seconds, result.starts = time.perf_counter() - t0, starts
        result.success = result.success and self.violation(result.gait.vector()) <= tolerance
        return result

    def _solve(self, start: Gait, starts: int, seed: int, spread: float, max_iterations: int,
               tolerance: float) -> OptimizationResult:
        """Multi-start SLSQP from ``start`` and ``starts - 1`` seeded relative perturbations of it."""
        t0 = time.perf_counter()
        rng = np.random.default_rng(seed)
        x0 = start.vector()
        candidates = [x0] + [x0 * (1.0 + spread * rng.standard_normal(x0.size)) for _ in range(starts - 1)]
        best, history = None, []
        v = DampedLimitVariables(start)
        lower, upper = rate_bounds(start, MAX_RATE)
        for index, xs in enumerate(candidates):
            xs = np.clip(xs, lower, upper)
            watch = FeasibleStall(self.cost, self.violation, tolerance, self._reporter(index, len(candidates)))
            with np.errstate(all="ignore"):       # diverging trial points are rejected by value, not warned about
                sol = minimize(_on_gait(v, self.cost), v.to_solver(xs), jac=_gradient_on_gait(v, self.cost_gradient),
                               method="SLSQP", callback=_on_gait(v, watch), bounds=Bounds(lower, upper),
                               constraints=[{"type": "eq", "fun": _on_gait(v, self.equalities),
                                             "jac": _jacobian_on_gait(v, self.equality_jacobian)},
                                            {"type": "ineq", "fun": _on_gait(v, self.inequalities),
                                             "jac": _jacobian_on_gait(v, self.inequality_jacobian)}],
                               options={"maxiter": max_iterations, "ftol": 1e-12})
            sol.x = v.to_gait(sol.x)
            watch.apply(sol)
            violation = self.violation(sol.x)
            feasible = violation < tolerance
            history.append((float(sol.fun), float(violation), bool(sol.success and feasible)))
            rank = (not feasible, float(sol.fun) if feasible else violation)
            if best is None or rank < best[0]:
                best = (rank, sol)
        sol = best[1]
        point = self.point(sol.x)
        if point is None:
            sol.x = candidates[0]                  # report the violations at the start instead
            point = self.point(sol.x)
        if point is None:
            raise InfeasibleError("no start reached a configuration on the guard that satisfies (23)",
                                  domain=self.constraints.domain.name,
                                  hint="check the robot's guard_seed and the output combination")
        return self._result(sol, point, len(candidates), history, time.perf_counter() - t0, tolerance)

    def violations(self, x: np.ndarray) -> dict[str, float]:
        """Named constraint violations at x (only those violated)."""
        if self.point(x) is None:
            return {"(23) configuration on the guard exists": float("inf")}
        names = [f"(C1) {n}" for n in self.template.outputs] + [f"(C2) {n}" for n in self.template.outputs]
        names += ["(C2') y1 after impact"] * int(self.full_hzd) + ["zero-dynamics periodicity"] * int(
            self.periodicity is not None)
        names += ["step length = target"] * int(self.step_length is not None)
        names += ["v_hip = target speed"] * int(self.speed is not None)
        eq = dict(zip(names, np.abs(self.equalities(x))))
        ineq_names = ["(C3) swing foot strikes downward", "tau(vartheta) > 0", "tau(vartheta) <= max step time",
                      "impact impulse compressive", "trailing foot lifts off"]
        ineq_names += [f"swing foot above ground at {f:.0%} of the step" for f in self.fractions]
        ineq_names += self.periodicity.inequality_names if self.periodicity else []
        ineq = dict(zip(ineq_names, np.maximum(0.0, -self.inequalities(x))))
        return {k: float(v) for k, v in {**eq, **ineq}.items() if v > 1e-9}

    def violation(self, x: np.ndarray) -> float:
        """Largest violation of the equalities and inequalities at x."""
        return float(max(np.max(np.abs(self.equalities(x))), max(0.0, -np.min(self.inequalities(x)))))

    def _result(self, sol, point: PHZDPoint, starts: int, history, seconds: float, tol: float) -> OptimizationResult:
        g = self.gait(sol.x)
        functions, params = gait_terms(g)
        costs = {n: self.data.output_cost(n, functions[n], params[n]) for n in self.names}
        cors = {n: self.data.correlation(n, functions[n], params[n]) for n in self.names}
        ok = bool(sol.success) and self.violation(sol.x) < tol
        return OptimizationResult(g, point, float(sum(costs.values())), costs, cors, ok, str(sol.message), starts,
                                  int(sol.nit), seconds, history)


def _on_gait(v: DampedLimitVariables, f):
    """f of the gait vector as a function of the solver's variables z."""
    return lambda z: f(v.to_gait(z))


def _gradient_on_gait(v: DampedLimitVariables, gradient):
    """The gradient in z of a function whose gradient in the gait vector is ``gradient`` (chain rule)."""
    return lambda z: v.jacobian(z).T @ gradient(v.to_gait(z))


def _jacobian_on_gait(v: DampedLimitVariables, jacobian):
    """The Jacobian in z of rows whose Jacobian in the gait vector is ``jacobian`` (chain rule)."""
    return lambda z: jacobian(v.to_gait(z)) @ v.jacobian(z)
