"""The cheapest near-feasible point a solver has evaluated, and a stop once it no longer improves.

IPOPT with a limited-memory Hessian can reach a gait problem's constraint surface and then wander
along it until its iteration limit, its last iterate no better than many it passed
(docs/collocation.md). This wrapper of a :class:`SparseNLP` records every point whose rows
IPOPT evaluates and keeps the cheapest one within NEAR of every row and bound, for
:mod:`constraint_projection` to finish; as IPOPT's monitor it asks for a stop when that cost has
not fallen by a relative STALL_RTOL for STALL_ITERATIONS iterations (or the caller's window), or when
none has come in FIND_ITERATIONS (the solve is going nowhere).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hzd_cli.model.optimization.constraint_projection import violation
from hzd_cli.model.optimization.sparse_nlp import SparseNLP

#: Largest violation (the NLP's row units) of a point worth projecting: Newton's projection
#: converges from there in two or three steps.
NEAR = 1e-3
#: Iterations without a cheaper near-feasible point after which the solve is stopped.
STALL_ITERATIONS = 40
#: The same for a warm start of its own problem: a design already, which the solve only polishes
#: (its cost and time against STALL_ITERATIONS: docs/collocation.md).
POLISH_STALL_ITERATIONS = 20
#: Relative cost decrease that counts as an improvement.
STALL_RTOL = 1e-3
#: Iterations after which a solve that has evaluated no near-feasible point is abandoned (what AMBER2's
#: fits need: docs/collocation.md).
FIND_ITERATIONS = 300


class CheapestNearFeasible:
    """A SparseNLP that records its cheapest near-feasible evaluated point (module docstring).

    Attributes:
        best: That point (n,), or None; best_cost, best_violation: its cost and violation.
        improved_at: The iteration at which it last improved by STALL_RTOL.
        stall_iterations: Iterations without such an improvement after which :meth:`stop` asks to stop.
    """

    def __init__(self, nlp: SparseNLP, stall_iterations: int = STALL_ITERATIONS) -> None:
        self.nlp = nlp
        self.stall_iterations = stall_iterations
        self.best: np.ndarray | None = None
        self.best_cost = np.inf
        self.best_violation = np.inf
        self.improved_at = 0
        self._reference_cost = np.inf
        self._iteration = 0

    def __getattr__(self, name: str) -> Any:
        return getattr(self.nlp, name)

    def constraints(self, x: np.ndarray) -> np.ndarray:
        g = self.nlp.constraints(x)
        worst = violation(self.nlp, x, np.asarray(g, dtype=float))
        if worst <= NEAR:
            cost = float(self.nlp.objective(x))
            if cost < self.best_cost:
                self.best, self.best_cost, self.best_violation = np.array(x, dtype=float), cost, worst
            if self._reference_cost == np.inf or cost < self._reference_cost - STALL_RTOL * abs(self._reference_cost):
                self._reference_cost, self.improved_at = cost, self._iteration
        return g

    def stop(self, iteration: int) -> bool:
        """IPOPT's monitor at an iteration: True once the cheapest near-feasible cost has stalled, or
        no near-feasible point has come in FIND_ITERATIONS."""
        self._iteration = iteration
        if self.best is None:
            return iteration >= FIND_ITERATIONS
        return iteration - self.improved_at >= self.stall_iterations
