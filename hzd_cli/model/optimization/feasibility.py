"""Levenberg-Marquardt on a system of equality and inequality constraints.

Finds x with e(x) = 0 and g(x) >= 0 near a start by minimizing the violation

    m(x) = |e(x)|^2 + |min(0, g(x))|^2,

each step from the linearized problem, with *all* inequality rows in it:

    d = argmin |e + J_e d|^2 + |min(0, g + J_g d)|^2 + lambda |D d|^2      (1)

(D: the column norms of the Jacobian, as MINPACK's scaling). Solving (1) by a
semismooth Newton iteration on its active set costs nothing next to one Jacobian of
the gait constructions. A least-squares solver that linearizes only the rows violated
at the current point (scipy's ``least_squares`` on min(0, g)) steps across the
satisfied ones and zig-zags: measured on AMBER2's former HIO problem, 250 evaluations left a
violation of 1.5e-2. The damping lambda follows the ratio of the actual to the
predicted decrease of m (Nocedal & Wright, Alg. 4.1 with the Marquardt update).

Where a Jacobian costs many evaluations (difference Jacobians of a simulated gait: one per
parameter), ``refresh`` > 1 reuses it: after each accepted step d the Jacobians of e and g
get Broyden's rank-one update J + (c - J d) d^T / |d|^2 with c the observed change of the
rows (Nocedal & Wright (11.27)), and a new difference Jacobian is taken after ``refresh``
accepted steps, or at once when a step from an updated Jacobian fails (before any extra
damping: the model, not the step length, is then the likelier culprit).
"""

from __future__ import annotations

import logging
import time
from typing import Callable

import numpy as np
from scipy.optimize import OptimizeResult

log = logging.getLogger(__name__)


#: Semismooth Newton iterations of the subproblem (1) (its active set settles in a few).
SUBPROBLEM_ITERATIONS = 40


def linearized_step(e: np.ndarray, Je: np.ndarray, g: np.ndarray, Jg: np.ndarray, damping: np.ndarray) -> np.ndarray:
    """The minimizer d (n,) of (1) for the diagonal damping lambda D^2 given as ``damping`` (n,).

    Args:
        e, Je: Equality residuals (m_e,) and their Jacobian (m_e, n).
        g, Jg: Inequality values (m_g,) (>= 0 holds) and their Jacobian (m_g, n).
    """
    d = np.zeros(Je.shape[1])
    active = g < 0.0
    for _ in range(SUBPROBLEM_ITERATIONS):
        A = np.vstack([Je, Jg[active]])
        r = np.concatenate([e, g[active]])
        d_new = np.linalg.solve(A.T @ A + np.diag(damping), -A.T @ r)
        new_active = g + Jg @ d_new < 0.0
        d = d_new
        if np.array_equal(new_active, active):
            break
        active = new_active
    return d


def broyden_update(J: np.ndarray, d: np.ndarray, change: np.ndarray) -> np.ndarray:
    """Broyden's rank-one update (m, n) of J (m, n) after the step d (n,) that changed the rows by
    ``change`` (m,): the least change of J for which J d = change."""
    return J + np.outer(change - J @ d, d) / float(d @ d)


def broyden_updates(Je: np.ndarray, Jg: np.ndarray, d: np.ndarray, e: np.ndarray, e_new: np.ndarray,
                    g: np.ndarray, g_new: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(J_e, J_g) after the step d that took the rows from (e, g) to (e_new, g_new); g may carry
    box rows after J_g's (not updated: they are linear)."""
    k = Jg.shape[0]
    return broyden_update(Je, d, e_new - e), broyden_update(Jg, d, g_new[:k] - g[:k])


def box_rows(n: int, lower: np.ndarray | None, upper: np.ndarray | None
             ) -> tuple[Callable[[np.ndarray], np.ndarray], np.ndarray]:
    """The box lower <= x <= upper (n,) as inequality rows b(x) >= 0, its infinite sides dropped:
    (x -> b (k,), db/dx (k, n))."""
    lo = np.full(n, -np.inf) if lower is None else np.asarray(lower, float)
    hi = np.full(n, np.inf) if upper is None else np.asarray(upper, float)
    finite_lo, finite_hi = np.isfinite(lo), np.isfinite(hi)
    eye = np.eye(n)
    return (lambda x: np.concatenate([(x - lo)[finite_lo], (hi - x)[finite_hi]]),
            np.vstack([eye[finite_lo], -eye[finite_hi]]))


def largest_violation(e: np.ndarray, g: np.ndarray) -> float:
    """max(|e|, -g, 0): the largest equality residual or inequality violation."""
    return max(float(np.max(np.abs(e), initial=0.0)), float(-np.min(g, initial=0.0)))


def squared_violation(e: np.ndarray, g: np.ndarray) -> float:
    """m = |e|^2 + |min(0, g)|^2."""
    return float(e @ e + np.sum(np.minimum(0.0, g) ** 2))


def model_violation(e: np.ndarray, Je: np.ndarray, g: np.ndarray, Jg: np.ndarray, d: np.ndarray) -> float:
    """The violation of the linearized constraints after the step d (the model of m in (1))."""
    return squared_violation(e + Je @ d, g + Jg @ d)


def solve_feasibility(constraints: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
                      jacobians: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], x0: np.ndarray, *,
                      lower: np.ndarray | None = None, upper: np.ndarray | None = None, tolerance: float = 1e-8,
                      max_evaluations: int = 200, label: str = "feasibility", refresh: int = 1) -> OptimizeResult:
    """Levenberg-Marquardt on (e(x) = 0, g(x) >= 0) from x0, inside the box [lower, upper]
    (a cost under these constraints: :mod:`hzd_cli.model.optimization.constrained_least_squares`).

    Args:
        constraints: x -> (e (m_e,), g (m_g,)).
        jacobians: x -> (J_e (m_e, n), J_g (m_g, n)).
        x0: Start (n,).
        lower, upper: Box (n,) (the box rows join g).
        tolerance: Stop when max(|e|, -g) <= tolerance.
        max_evaluations: Limit on constraint evaluations (a Jacobian counts one).
        refresh: Accepted steps per Jacobian from ``jacobians`` (1: plain Levenberg-Marquardt;
            more: Broyden updates in between, module docstring).

    Returns:
        scipy's OptimizeResult with x, success, message, nfev (evaluations), njev, violation, seconds.
    """
    n = x0.size
    box, box_jacobian = box_rows(n, lower, upper)

    def evaluate(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(equalities, inequalities with the box rows)."""
        e, g = constraints(x)
        return e, np.concatenate([g, box(x)])

    t0 = time.perf_counter()
    x = np.asarray(x0, float).copy()
    e, g = evaluate(x)
    m, evaluations, njev, lam, scale = squared_violation(e, g), 1, 0, 1e-3, np.zeros(n)
    message = "evaluation limit reached"
    Je = Jg = None
    age = refresh                       # accepted steps since the last difference Jacobian
    while evaluations < max_evaluations:
        if largest_violation(e, g) <= tolerance:
            message = f"constraints hold to {tolerance:g}"
            break
        fresh = age >= refresh
        if fresh and evaluations + 1 >= max_evaluations:
            break                       # no evaluation would be left for a step from a new Jacobian
        if fresh:
            Je, Jg = jacobians(x)
            njev += 1
            evaluations += 1
            age = 0
        Jg_box = np.vstack([Jg, box_jacobian])
        scale = np.maximum(scale, np.sqrt(np.sum(Je ** 2, axis=0) + np.sum(Jg ** 2, axis=0)))
        D2 = np.maximum(scale, 1e-8) ** 2
        log.info(f"{label}: violation {largest_violation(e, g):.2e}, merit {m:.3e}, damping {lam:.1e}, "
                 f"{'' if fresh else 'updated '}Jacobian {njev}, {time.perf_counter() - t0:.0f} s")
        accepted = False
        while evaluations < max_evaluations and lam < 1e12:
            d = linearized_step(e, Je, g, Jg_box, lam * D2)
            predicted = m - model_violation(e, Je, g, Jg_box, d)
            x_try = x + d
            e_try, g_try = evaluate(x_try)
            evaluations += 1
            m_try = squared_violation(e_try, g_try)
            ratio = (m - m_try) / predicted if predicted > 0.0 else -1.0
            if ratio > 1e-4:
                if refresh > 1:
                    Je, Jg = broyden_updates(Je, Jg, d, e, e_try, g, g_try)
                x, e, g, m = x_try, e_try, g_try, m_try
                lam = lam / 10.0 if ratio > 0.75 else lam
                accepted, age = True, age + 1
                break
            if not fresh:
                break                   # an updated Jacobian's step failed: take a new one first
            lam *= 4.0
        if not accepted and not fresh:
            age = refresh
            continue
        if not accepted:
            message = ("evaluation limit reached" if evaluations >= max_evaluations else
                       "no step decreases the violation (a local minimum of it: locally infeasible)")
            break
    worst = largest_violation(e, g)
    return OptimizeResult(x=x, success=worst <= tolerance, message=message, nfev=evaluations, njev=njev,
                          violation=worst, seconds=time.perf_counter() - t0)
