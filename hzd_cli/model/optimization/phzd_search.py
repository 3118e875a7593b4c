"""The multi-start IPOPT search for Ames Theorem 1 on a fully actuated gait.

Each start solves :class:`~hzd_cli.model.optimization.phzd_nlp.PHZDNLP` without clearance
rows: most gaits clear the ground anyway. The starts are ranked by the rows they were solved
with (the cheapest that meets them, else the least violated), and only the best is then checked at
DENSE_FRACTIONS of the step; where its swing foot is below MIN_CLEARANCE, exactly those
fractions become rows and the problem is re-solved from it, and again with the fractions
violated then, until the dense check passes (constraint generation: a solution of the
relaxed problem that meets every dense row solves the dense problem). The starts are the
given gait and ``starts - 1`` seeded relative perturbations of it (the same seed gives the
same result). IPOPT works in the variables scaled by the cost's Gauss-Newton diagonal
(:func:`cost_scale`, :mod:`hzd_cli.model.optimization.variable_scaling`); measurements in
docs/performance.md.
"""

from __future__ import annotations

import logging
import time
from dataclasses import replace

import numpy as np

from hzd_cli.errors import InfeasibleError
from hzd_cli.model.optimization.ipopt_solver import WARM_START, IpoptOptions, solve
from hzd_cli.model.optimization.phzd_nlp import MIN_CLEARANCE, PHZDNLP, PHZDTargets
from hzd_cli.model.optimization.phzd_problem import DENSE_FRACTIONS, OptimizationResult
from hzd_cli.model.optimization.sparse_nlp import NLPResult
from hzd_cli.model.optimization.variable_scaling import ScaledVariables
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs, gait_terms
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints

log = logging.getLogger(__name__)

#: Rounds of adding violated clearance fractions before all of DENSE_FRACTIONS are imposed.
CLEARANCE_ROUNDS = 3
#: IPOPT settings: the problem is small and dense (n = 16 for four CWF outputs), so the L-BFGS
#: Hessian keeps a history as long as n; equalities must hold to the stage's 1e-8.
OPTIONS = IpoptOptions(tol=1e-9, constr_viol_tol=1e-10, acceptable_tol=1e-7, max_iter=200,
                       limited_memory_max_history=16, progress_every=0,
                       extra={"bound_relax_factor": 1e-12})


def starting_points(x0: np.ndarray, starts: int, seed: int, spread: float) -> list[np.ndarray]:
    """x0 and ``starts - 1`` relative perturbations x0 (1 + spread N(0, 1)) from numpy's generator of ``seed``."""
    rng = np.random.default_rng(seed)
    return [x0] + [x0 * (1.0 + spread * rng.standard_normal(x0.size)) for _ in range(starts - 1)]


def cost_scale(data: HumanOutputs, gait: Gait) -> np.ndarray:
    """D = 1 / sqrt(diag(2 Jr^T Jr)) of the cost's Gauss-Newton Hessian at the gait (n,), 1 where it vanishes.

    Jr is the Jacobian of the weighted residuals whose squared norm is Cost_HD (Ames (11)).
    """
    functions, params = gait_terms(gait)
    jacobian = data.residual_jacobian(functions, params)
    curvature = 2.0 * np.einsum("ij,ij->j", jacobian, jacobian)
    return np.where(curvature > 0.0, 1.0 / np.sqrt(np.where(curvature > 0.0, curvature, 1.0)), 1.0)


class PHZDSearch:
    """Theorem 1 for one robot, output combination and subject, solved by multi-start IPOPT.

    Args:
        constraints: The closed-form PHZD constructions of the robot.
        data: The subject's human outputs (for the cost (11)).
        template: A gait fixing the outputs and their walking functions.
        targets: Bounds and optional targets (:class:`PHZDTargets`).
        options: IPOPT settings.
    """

    def __init__(self, constraints: PHZDConstraints, data: HumanOutputs, template: Gait, targets: PHZDTargets,
                 options: IpoptOptions = OPTIONS) -> None:
        self.constraints, self.data, self.template, self.targets, self.options = (
            constraints, data, template, targets, options)
        self._checker = self.problem(DENSE_FRACTIONS, template.vector())
        self._ranker = self.problem(np.empty(0), template.vector())
        self.scale = cost_scale(data, template)

    def problem(self, fractions: np.ndarray, x0: np.ndarray) -> PHZDNLP:
        """The NLP with clearance rows at ``fractions`` from x0."""
        return PHZDNLP(self.constraints, self.data, self.template, self.targets, fractions, x0)

    def violations(self, x: np.ndarray) -> dict[str, float]:
        """Named violations at x, with clearance at every dense fraction."""
        return self._checker.violations(x)

    def violation(self, x: np.ndarray) -> float:
        """Largest violation at x, with clearance at every dense fraction (inf without a PHZD point)."""
        return self._checker.violation(x)

    def solve(self, start: Gait, *, starts: int = 3, seed: int = 0, spread: float = 0.05,
              tolerance: float = 1e-8) -> OptimizationResult:
        """Multi-start IPOPT from ``start``, then clearance rows where the best start scuffs."""
        t0 = time.perf_counter()
        candidates = starting_points(start.vector(), starts, seed, spread)
        solutions, history = [], []
        for index, xs in enumerate(candidates):
            sol = self._run(np.empty(0), xs)
            violation = self._ranker.violation(sol.x)      # its own rows: the dense clearance is the best's
            history.append((float(sol.f), float(violation), bool(sol.success and violation < tolerance)))
            solutions.append(sol)
            log.info(f"optimize: start {index + 1}/{len(candidates)}: cost {sol.f:.6f}, violation {violation:.2e}, "
                     f"{sol.iterations} IPOPT iterations ({sol.status})")
        # the cheapest feasible start, else the least violated one
        ranks = [(v >= tolerance, f if v < tolerance else v) for f, v, _ in history]
        sol = self._clear_ground(solutions[min(range(len(ranks)), key=ranks.__getitem__)], tolerance)
        if self._checker.point(sol.x) is None:
            sol.x = candidates[0]                   # report the violations at the start instead
        if self._checker.point(sol.x) is None:
            raise InfeasibleError("no start reached a configuration on the guard that satisfies (23)",
                                  domain=self.constraints.domain.name,
                                  hint="check the robot's guard_seed and the output combination")
        return self._result(sol, len(candidates), history, time.perf_counter() - t0, tolerance)

    def _run(self, fractions: np.ndarray, x0: np.ndarray, warm: bool = False) -> NLPResult:
        """IPOPT on the problem in the scaled variables; the result's x unscaled. ``warm``: x0 solves
        the problem but for a few clearance rows, so IPOPT starts with a small barrier (WARM_START)."""
        scaled = ScaledVariables(self.problem(fractions, x0), self.scale)
        options = replace(self.options, extra={**WARM_START, **self.options.extra}) if warm else self.options
        sol = solve(scaled, options)
        sol.x = scaled.x_of(sol.x)
        return sol

    def _clear_ground(self, sol: NLPResult, tolerance: float) -> NLPResult:
        """Re-solve with the dense fractions the swing foot violates as rows, until none is violated.

        Only a solve IPOPT finished refines so: rounds from an infeasible point only rediscover it, each
        with more rows and longer.
        """
        imposed = np.empty(0)
        for round_ in range(CLEARANCE_ROUNDS + 1):
            if not sol.success or self._checker.point(sol.x) is None:
                return sol
            heights = self._checker.evaluation(sol.x).heights
            scuffing = DENSE_FRACTIONS[heights < MIN_CLEARANCE - tolerance]
            if not scuffing.size:
                return sol
            imposed = DENSE_FRACTIONS if round_ == CLEARANCE_ROUNDS else np.union1d(imposed, scuffing)
            log.info(f"optimize: the swing foot scuffs at {', '.join(f'{f:.0%}' for f in scuffing)} of the step; "
                     f"re-solving with clearance at {imposed.size} fractions")
            sol = self._run(imposed, sol.x, warm=True)
        return sol

    def _result(self, sol: NLPResult, starts: int, history, seconds: float, tolerance: float) -> OptimizationResult:
        gait = self.template.with_vector(sol.x)
        functions, params = gait_terms(gait)
        names = (gait.velocity_output,) + gait.outputs
        costs = {n: self.data.output_cost(n, functions[n], params[n]) for n in names}
        correlations = {n: self.data.correlation(n, functions[n], params[n]) for n in names}
        ok = bool(sol.success) and self.violation(sol.x) < tolerance
        return OptimizationResult(gait, self._checker.point(sol.x), float(sum(costs.values())), costs, correlations,
                                  ok, f"IPOPT: {sol.status}", starts, int(sol.iterations), seconds, history)
