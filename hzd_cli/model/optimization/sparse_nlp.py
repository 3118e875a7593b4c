"""A sparse nonlinear program with exact first derivatives, and the result of solving one.

The problem is

    minimize f(x)  subject to  lbx <= x <= ubx,  lbg <= g(x) <= ubg,

with x of size n and g of size m; a row with lbg == ubg is an equality, an infinite bound is
no bound. The Jacobian of g has a fixed sparsity pattern, given once as COO (rows, cols) and
evaluated as the values in that order, so that a solver can factor the same structure at
every iteration. Solvers: :mod:`hzd_cli.model.optimization.ipopt_solver`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from hzd_cli.errors import InfeasibleError

#: How many of the most violated rows an :class:`InfeasibleError` lists.
REPORTED_ROWS = 5


@runtime_checkable
class SparseNLP(Protocol):
    """min f(x) s.t. lbx <= x <= ubx, lbg <= g(x) <= ubg, with a fixed sparse Jacobian of g.

    Attributes:
        n: Number of variables.
        m: Number of constraint rows (0 allowed).
        x0: Start (n,).
        lbx, ubx: Variable bounds (n,), -inf / +inf where there is none.
        lbg, ubg: Constraint bounds (m,), equal for an equality row.
    """

    n: int
    m: int
    x0: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray

    def objective(self, x: np.ndarray) -> float:
        """f(x) for x (n,)."""
        ...

    def gradient(self, x: np.ndarray) -> np.ndarray:
        """df/dx (n,)."""
        ...

    def constraints(self, x: np.ndarray) -> np.ndarray:
        """g(x) (m,)."""
        ...

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) of the structural nonzeros of dg/dx, each (nnz,), without duplicates.

        The same at every call: the solver reads it once."""
        ...

    def jacobian_values(self, x: np.ndarray) -> np.ndarray:
        """dg/dx at x in the order of :meth:`jacobian_structure` (nnz,)."""
        ...


def checked_structure(nlp: SparseNLP) -> tuple[np.ndarray, np.ndarray]:
    """The problem's Jacobian pattern as int64 arrays, after checking sizes, bounds and pattern.

    Raises ValueError naming the first inconsistency: a solver given a wrong size or a
    duplicated entry fails later with a message about its internals instead.
    """
    n, m = int(nlp.n), int(nlp.m)
    for name, size in (("x0", n), ("lbx", n), ("ubx", n), ("lbg", m), ("ubg", m)):
        shape = np.shape(getattr(nlp, name))
        if shape != (size,):
            raise ValueError(f"{name} has shape {shape}, expected ({size},)")
    for lower, upper in (("lbx", "ubx"), ("lbg", "ubg")):
        bad = np.flatnonzero(np.asarray(getattr(nlp, lower)) > np.asarray(getattr(nlp, upper)))
        if bad.size:
            raise ValueError(f"{lower}[{bad[0]}] > {upper}[{bad[0]}]: an empty range")
    rows, cols = (np.asarray(a, dtype=np.int64) for a in nlp.jacobian_structure())
    if rows.ndim != 1 or rows.shape != cols.shape:
        raise ValueError(f"jacobian_structure: rows {rows.shape} and cols {cols.shape} must be equal 1-D shapes")
    if rows.size and (rows.min() < 0 or rows.max() >= m or cols.min() < 0 or cols.max() >= n):
        raise ValueError(f"jacobian_structure: an entry lies outside the {m} x {n} Jacobian")
    keys = rows * n + cols
    unique, counts = np.unique(keys, return_counts=True)
    if unique.size != keys.size:
        duplicate = unique[np.argmax(counts > 1)]
        raise ValueError(f"jacobian_structure: entry (row {duplicate // n}, col {duplicate % n}) "
                         "appears more than once; list each nonzero once")
    return rows, cols


def bound_violations(values: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """max(lower - values, values - upper, 0) elementwise: how far each entry lies outside its range."""
    return np.maximum(np.maximum(lower - values, values - upper), 0.0)


@dataclass
class NLPResult:
    """What a solver returns: the point, its values and multipliers, and how it got there.

    Multipliers follow the Lagrangian L = f + lam_g . g + lam_x . x, so at a solution
    grad f + J^T lam_g + lam_x = 0, with lam > 0 at an active upper bound, lam < 0 at an
    active lower bound.

    Attributes:
        x: Final point (n,).
        f: f(x), evaluated by the problem.
        g: g(x) (m,), evaluated by the problem.
        lam_g: Constraint multipliers (m,).
        lam_x: Bound multipliers (n,).
        status: The solver's own return status (IPOPT's, e.g. ``Solve_Succeeded``).
        success: The solver reports convergence (to its tolerance or its acceptable one).
        iterations: Solver iterations.
        evaluations: Calls of each problem method ('objective', 'gradient', 'constraints',
            'jacobian_values').
        wall_seconds: Wall time of the whole solve [s].
        callback_seconds: Wall time inside the adapter's callbacks, problem included [s].
        problem_seconds: Wall time inside the problem's methods [s].
        max_violation: Largest violation of a variable bound or a constraint bound at x,
            computed from x and g.
        worst: Where max_violation occurs: ('x', index), ('g', index), or ('', -1) if nowhere.
        tolerance: Violation that :meth:`check` accepts by default (the solve's constr_viol_tol).
        lbx, ubx, lbg, ubg: The bounds solved under (for :meth:`check`).
    """

    x: np.ndarray
    f: float
    g: np.ndarray
    lam_g: np.ndarray
    lam_x: np.ndarray
    status: str
    success: bool
    iterations: int
    evaluations: dict[str, int]
    wall_seconds: float
    callback_seconds: float
    problem_seconds: float
    lbx: np.ndarray = field(repr=False)
    ubx: np.ndarray = field(repr=False)
    lbg: np.ndarray = field(repr=False)
    ubg: np.ndarray = field(repr=False)
    tolerance: float = 1e-6
    max_violation: float = field(init=False)
    worst: tuple[str, int] = field(init=False)

    def __post_init__(self) -> None:
        vx = bound_violations(self.x, self.lbx, self.ubx)
        vg = bound_violations(self.g, self.lbg, self.ubg)
        ix = int(np.argmax(vx)) if vx.size else -1
        ig = int(np.argmax(vg)) if vg.size else -1
        worst_x = vx[ix] if vx.size else 0.0
        worst_g = vg[ig] if vg.size else 0.0
        self.max_violation = float(max(worst_x, worst_g))
        if self.max_violation == 0.0:
            self.worst = ("", -1)
        else:
            self.worst = ("g", ig) if worst_g >= worst_x else ("x", ix)

    def check(self, tolerance: float | None = None) -> NLPResult:
        """Return self if no bound is violated by more than tolerance, else raise InfeasibleError.

        Args:
            tolerance: Largest accepted violation, absolute in the units of each row
                (default: :attr:`tolerance`).

        Raises:
            InfeasibleError: listing the most violated rows ('g[17]', 'x[3]') with their
                violations, and the solver's status.
        """
        tol = self.tolerance if tolerance is None else tolerance
        if self.max_violation <= tol:
            return self
        residuals = {}
        for name, values, lower, upper in (("g", self.g, self.lbg, self.ubg), ("x", self.x, self.lbx, self.ubx)):
            violation = bound_violations(values, lower, upper)
            for i in np.argsort(violation)[::-1][:REPORTED_ROWS]:
                if violation[i] > tol:
                    residuals[f"{name}[{i}]"] = float(violation[i])
        residuals = dict(sorted(residuals.items(), key=lambda item: -item[1])[:REPORTED_ROWS])
        kind, i = self.worst
        values, lower, upper = ((self.g, self.lbg, self.ubg) if kind == "g" else (self.x, self.lbx, self.ubx))
        count = int(np.sum(bound_violations(self.g, self.lbg, self.ubg) > tol)
                    + np.sum(bound_violations(self.x, self.lbx, self.ubx) > tol))
        message = (f"the solver stopped with status '{self.status}' after {self.iterations} iterations at a point "
                   f"that violates {count} bound(s) by more than {tol:.3g}; the worst, {kind}[{i}] = "
                   f"{values[i]:.6g}, lies {self.max_violation:.3g} outside [{lower[i]:.6g}, {upper[i]:.6g}]")
        if self.status == "Infeasible_Problem_Detected":
            hint = "the constraints are likely contradictory: check their bounds, or relax the rows listed"
        elif self.success:
            hint = "tighten constr_viol_tol to the tolerance checked here, or scale the rows listed"
        else:
            hint = "start nearer a feasible point, allow more iterations or time, or check the rows listed"
        raise InfeasibleError(message, residuals=residuals, hint=hint)
