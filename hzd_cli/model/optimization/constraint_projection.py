"""The nearest point that meets every row of a sparse NLP: Newton's projection onto its constraints.

Used for a solver's point that stalled near the constraint surface and for a gait resampled on a
finer mesh (its rows met only to the coarse mesh's error): both are a Newton projection away from
a feasible point. Each step is the minimum-norm correction

    dx = argmin |dx|^2  subject to  J_A dx = -r_A,

over the active rows A: the equalities, and the inequalities and variable bounds crossed at
this step or an earlier one (held at the bound they crossed, so that the steps do not zig-zag
across it), solved through the sparse KKT system
[[I, J_A^T], [J_A, -delta I]] (delta regularizes rows that are dependent at the point). Its
convergence is quadratic (Gauss-Newton on a zero residual): two or three steps from 1e-3. A step
that multiplies the largest violation by GROWTH or more is not taken (Newton's step far outside
the region where the rows are nearly linear), and the projection ends there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from hzd_cli.model.optimization.sparse_nlp import SparseNLP, bound_violations

#: Newton steps before the projection gives up.
ITERATIONS = 10
#: Largest violation of a projected point (rows and bounds, in the NLP's own units).
TOLERANCE = 1e-10
#: Growth of the largest violation in one step at which the projection stops (a held bound or row
#: newly added may raise it for a step; divergence raises it by orders of magnitude).
GROWTH = 10.0
#: Regularization of the KKT system's constraint block.
DELTA = 1e-12


@dataclass(frozen=True)
class Projection:
    """A projected point (n,), its largest violation, the Newton steps taken and |x - x0|."""

    x: np.ndarray
    max_violation: float
    steps: int
    distance: float

    @property
    def feasible(self) -> bool:
        return self.max_violation <= TOLERANCE


def violation(nlp: SparseNLP, x: np.ndarray, g: np.ndarray) -> float:
    """Largest violation of a row range or a variable bound at x with rows g."""
    return float(max(bound_violations(g, nlp.lbg, nlp.ubg).max(initial=0.0),
                     bound_violations(x, nlp.lbx, nlp.ubx).max(initial=0.0)))


def project(nlp: SparseNLP, x0: np.ndarray, iterations: int = ITERATIONS) -> Projection:
    """Newton's projection of x0 onto the NLP's rows and bounds (module docstring).

    Returns the last point even if it is not feasible (then ``feasible`` is False).
    """
    rows, cols = (np.asarray(a, dtype=np.int64) for a in nlp.jacobian_structure())
    lbg, ubg, lbx, ubx = (np.asarray(a, dtype=float) for a in (nlp.lbg, nlp.ubg, nlp.lbx, nlp.ubx))
    x = np.array(x0, dtype=float)
    held_rows, held_bounds = lbg == ubg, np.zeros(nlp.n, dtype=bool)
    g, worst = _rows_at(nlp, x)
    steps = 0
    while worst > TOLERANCE and steps < iterations:
        held_rows |= (g < lbg) | (g > ubg)
        held_bounds |= (x < lbx) | (x > ubx)
        rows_at, bounds_at = np.flatnonzero(held_rows), np.flatnonzero(held_bounds)
        jacobian = sp.csr_matrix((nlp.jacobian_values(x), (rows, cols)), shape=(nlp.m, nlp.n))[rows_at]
        unit_rows = sp.csr_matrix((np.ones(bounds_at.size), (np.arange(bounds_at.size), bounds_at)),
                                  shape=(bounds_at.size, nlp.n))
        residual = np.concatenate([(g - _bound_of(g, lbg, ubg))[rows_at], (x - _bound_of(x, lbx, ubx))[bounds_at]])
        trial = x + _minimum_norm_step(sp.vstack([jacobian, unit_rows]).tocsc(), residual)
        g_trial, worst_trial = _rows_at(nlp, trial)
        if not worst_trial < GROWTH * worst:      # divergence, a singular system, rows without a value
            break
        x, g, worst, steps = trial, g_trial, worst_trial, steps + 1
    return Projection(x, worst, steps, float(np.linalg.norm(x - x0)))


def _rows_at(nlp: SparseNLP, x: np.ndarray) -> tuple[np.ndarray, float]:
    """The rows at x and the largest violation (inf where x or a row is not finite)."""
    if not np.all(np.isfinite(x)):
        return np.full(nlp.m, np.nan), np.inf
    g = np.asarray(nlp.constraints(x), dtype=float)
    return g, violation(nlp, x, g) if np.all(np.isfinite(g)) else np.inf


def _bound_of(values: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """The bound each entry is held at: the nearer one (an equality's value; a one-sided range's finite one)."""
    to_lower = np.abs(values - lower) <= np.abs(values - upper)
    return np.where(to_lower, lower, upper)


def _minimum_norm_step(jacobian: sp.csc_matrix, residual: np.ndarray) -> np.ndarray:
    """dx (n,) of least norm with jacobian dx = -residual, by the regularized KKT system."""
    m, n = jacobian.shape
    kkt = sp.bmat([[sp.identity(n), jacobian.T], [jacobian, -DELTA * sp.identity(m)]], format="csc")
    return spla.spsolve(kkt, np.concatenate([np.zeros(n), -residual]))[:n]
