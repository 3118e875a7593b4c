"""What a simulation-based multi-domain gait optimization returns, and its solver.

Zhao's SLIP-inspired optimization (63) of Appendix B (ATRIAS,
:mod:`hzd_cli.model.optimization.slip_inspired`) extends the parameters alpha to beta with a few
numbers that fix a point of the zero dynamics surface (hip positions, pre-impact zero-dynamics
state), imposes named equality and inequality constraints on simulated steps and returns a
:class:`MultiDomainResult`, which the optimize stage writes and ``simulate`` / ``stability`` /
``export-trajectory`` read like any gait. (Its human-data twin, Appendix A, is designed by direct
collocation instead: :mod:`hzd_cli.model.optimization.collocation`.)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from hzd_cli.model.optimization.constrained_least_squares import (
    solve_constrained_least_squares,
)
from hzd_cli.model.optimization.feasibility import largest_violation, solve_feasibility
from hzd_cli.model.outputs.gait import Gait


@dataclass
class MultiDomainResult:
    """Outcome of a multi-domain optimization.

    Attributes:
        gait: alpha* (with its per-domain outputs and tau offset y_sa(theta+)).
        x_minus: The designed state on the last domain's guard before the major impact (2 nv,).
        extras: The parameters of beta beyond alpha, by name.
        cost: The cost at beta* ((57) or (59)).
        equalities: Constraint name -> |residual| at beta*.
        inequalities: Constraint name -> margin at beta* (>= 0 where satisfied).
        success: The solver converged and every constraint holds to tolerance.
        message: Solver message.
        iterations: Solver iterations; evaluations: constraint evaluations.
        seconds: Wall-clock time [s].
        curves: Named arrays for reports and figures (e.g. robot and reference outputs over the step).
    """

    gait: Gait
    x_minus: np.ndarray
    extras: dict[str, float]
    cost: float
    equalities: dict[str, float]
    inequalities: dict[str, float]
    success: bool
    message: str
    iterations: int
    evaluations: int
    seconds: float
    curves: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def max_equality(self) -> float:
        return max(self.equalities.values(), default=0.0)

    @property
    def worst_inequality(self) -> float:
        """The smallest margin (negative: violated)."""
        return min(self.inequalities.values(), default=0.0)

    def violated(self, tolerance: float) -> dict[str, float]:
        """Constraint name -> violation, for those violated by more than ``tolerance``."""
        out = {k: v for k, v in self.equalities.items() if v > tolerance}
        out.update({k: -v for k, v in self.inequalities.items() if v < -tolerance})
        return out


_WORKER_PROBLEM = None


def _set_worker_problem(problem) -> None:
    global _WORKER_PROBLEM
    _WORKER_PROBLEM = problem


def _perturbed_constraints(problem, args: tuple[np.ndarray, int, float, object]) -> np.ndarray:
    """(equalities, inequalities) of ``problem`` at x + h e_k, its inner Newton solves started from
    ``warm`` (the problem's :meth:`warm_starts` after evaluating x; None: as they are)."""
    x, k, h, warm = args
    if warm is not None:
        problem.set_warm_starts(warm)
    xk = x.copy()
    xk[k] += h
    return np.concatenate([problem.equalities(xk), problem.inequalities(xk)])


def _constraint_column(args: tuple[np.ndarray, int, float, object]) -> np.ndarray:
    return _perturbed_constraints(_WORKER_PROBLEM, args)


class DifferenceJacobians:
    """Forward-difference Jacobians of a problem's equalities and inequalities, one sweep of
    evaluations for both, spread over ``workers`` forked processes (each with a copy of the problem).

    Where the problem solves equations inside its constraints by Newton from the last solution, it
    may offer ``warm_starts()`` / ``set_warm_starts(state)``: every column then starts them from the
    state the base point x left, in whichever process evaluates it. Otherwise a column's Newton
    starts from the column its process evaluated before, which depends on how the columns were
    shared out: measured on AMBER2's shipped gait, Jacobians at the same point differed by up to
    4e-5 relative between runs on 2 workers.

    Args:
        problem: Has ``equalities(x)`` and ``inequalities(x)``.
        step: Relative step h = step max(1, |x_k|).
        workers: Processes (1: in this process).
    """

    def __init__(self, problem, step: float, workers: int = 1) -> None:
        self.problem, self.step, self.workers = problem, step, max(1, int(workers))
        self._pool = None
        self._last: tuple[bytes, np.ndarray, np.ndarray] | None = None

    def __enter__(self) -> "DifferenceJacobians":
        if self.workers > 1:
            import multiprocessing
            self._pool = multiprocessing.get_context("fork").Pool(self.workers, _set_worker_problem, (self.problem,))
        return self

    def __exit__(self, *exc) -> None:
        if self._pool is not None:
            self._pool.terminate()
            self._pool = None

    def both(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        key = x.tobytes()
        if self._last is not None and self._last[0] == key:
            return self._last[1], self._last[2]
        e0, i0 = self.problem.equalities(x), self.problem.inequalities(x)
        f0 = np.concatenate([e0, i0])
        warm = self.problem.warm_starts() if hasattr(self.problem, "warm_starts") else None
        steps = [self.step * max(1.0, abs(v)) for v in x]
        tasks = [(x, k, h, warm) for k, h in enumerate(steps)]
        columns = (self._pool.map(_constraint_column, tasks) if self._pool is not None else
                   [_perturbed_constraints(self.problem, t) for t in tasks])
        if warm is not None:
            self.problem.set_warm_starts(warm)
        J = np.column_stack([(c - f0) / h for c, h in zip(columns, steps)])
        self._last = (key, J[:e0.size], J[e0.size:])
        return self._last[1], self._last[2]


class ConstrainedProblem(Protocol):
    """What :func:`restore_feasibility` needs of a problem in beta."""

    def cost(self, x: np.ndarray) -> float: ...

    def equalities(self, x: np.ndarray) -> np.ndarray: ...

    def inequalities(self, x: np.ndarray) -> np.ndarray: ...


def violation(problem: ConstrainedProblem, x: np.ndarray) -> float:
    """Largest equality residual or inequality violation at x."""
    return largest_violation(problem.equalities(x), problem.inequalities(x))


def restore_feasibility(problem: ConstrainedProblem, x0: np.ndarray, *, label: str, workers: int = 1,
                        step: float = 1e-6, bounds: list[tuple[float, float]] | None = None,
                        max_evaluations: int = 200, tolerance: float = 1e-8, objective=None, refresh: int = 1):
    """Levenberg-Marquardt on the constraints (:func:`hzd_cli.model.optimization.feasibility.solve_feasibility`),
    or with ``objective`` = (r(x), dr/dx(x)) the least squares |r|^2 on them
    (:func:`hzd_cli.model.optimization.constrained_least_squares.solve_constrained_least_squares`), with
    forward-difference Jacobians on ``workers`` processes, one per ``refresh`` accepted steps
    (Broyden updates in between). Returns scipy's OptimizeResult."""
    lower, upper = (np.array(b) for b in zip(*bounds)) if bounds else (None, None)
    common = dict(lower=lower, upper=upper, tolerance=tolerance, max_evaluations=max_evaluations, label=label,
                  refresh=refresh)
    with DifferenceJacobians(problem, step, workers) as jacobians:
        both = (lambda x: (problem.equalities(x), problem.inequalities(x)))
        if objective is not None:
            return solve_constrained_least_squares(both, jacobians.both, objective, x0, **common)
        return solve_feasibility(both, jacobians.both, x0, **common)
