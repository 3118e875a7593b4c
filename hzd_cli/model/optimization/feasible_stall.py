"""An SLSQP callback that stops the solver once it wanders off its best feasible point.

On the under-actuated Theorem-1 problem (Ames 2011 Sect. 6) in Ames's parameters SLSQP reached a
point that meets every constraint near the optimum within tens of iterations, then left it, trading
constraint violation for cost along the curve towards the walking functions' critically damped
limit, until its iteration limit (docs/performance.md); in the variables of
:mod:`~hzd_cli.model.optimization.damped_limit` it converges, and this stays a safeguard. The
callback keeps the cheapest iterate that meets the constraints to the tolerance and stops the solver
(``StopIteration``, which scipy's SLSQP honours) when STALL iterations in a row have not lowered that
cost by a relative RTOL.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

#: Iterations without a cheaper feasible iterate before the solver is stopped.
STALL = 10
#: Smallest relative cost decrease that counts as an improvement.
RTOL = 1e-10


class FeasibleStall:
    """SLSQP callback keeping the best feasible iterate (see the module docstring).

    Args:
        cost: The objective, f(x).
        violation: Largest constraint violation at x (>= 0).
        tolerance: Violation up to which an iterate counts as feasible.
        report: Called first with each iterate (progress output), or None.
    """

    def __init__(self, cost: Callable[[np.ndarray], float], violation: Callable[[np.ndarray], float],
                 tolerance: float, report: Callable[[np.ndarray], None] | None = None) -> None:
        self.cost, self.violation, self.tolerance, self.report = cost, violation, tolerance, report
        self.best: np.ndarray | None = None
        self.best_cost = np.inf
        self.since = 0
        self.stopped = False

    def __call__(self, xk: np.ndarray) -> None:
        if self.report is not None:
            self.report(xk)
        if self.violation(xk) <= self.tolerance:
            c = float(self.cost(xk))
            if self.best is None or c < self.best_cost - RTOL * abs(self.best_cost):
                self.best, self.best_cost, self.since = np.array(xk, dtype=float), c, 0
                return
        if self.best is not None:
            self.since += 1
            if self.since >= STALL:
                self.stopped = True
                raise StopIteration

    def apply(self, sol) -> None:
        """Put the best feasible iterate into scipy's result ``sol`` where the solver's own answer is worse
        or infeasible; a run this callback stopped counts as a success (a feasible point that STALL
        iterations did not improve on)."""
        if self.best is None:
            return
        if self.violation(sol.x) > self.tolerance or float(sol.fun) > self.best_cost:
            sol.x, sol.fun = self.best.copy(), self.best_cost
        if self.stopped:
            sol.success = True
            sol.message = f"stopped: no cheaper feasible point in {STALL} iterations"
