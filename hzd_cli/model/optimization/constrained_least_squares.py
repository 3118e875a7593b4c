"""Least squares under equality and inequality constraints: a composite-step Gauss-Newton SQP.

Minimizes |r(x)|^2 subject to e(x) = 0, g(x) >= 0 (e.g. Cost_HD of Zhao (57) over the
constraints of Appendix A). Each step d = n + t from the Jacobians at x:

* n, the normal step: the Levenberg-Marquardt step (1) of :mod:`hzd_cli.model.optimization.feasibility`
  on the constraints alone (damping at most :data:`NORMAL_DAMPING`: a Gauss-Newton step onto
  them), which lowers their linearized violation;
* t, the tangential step: the convex QP

      t = argmin |r + J_r (n + t)|^2 + (n + t)^T B (n + t) + lambda |D t|^2
          s.t. J_e t = 0,  J_g t >= -max(0, g + J_g n)                              (2)

  (each linearized row stays where n left it or gets better), solved by the primal
  active-set method of Nocedal & Wright Alg. 16.3 from t = 0. B (positive semidefinite) is the
  Lagrangian's curvature beyond Gauss-Newton, of the residuals and of lambda^T c, measured along
  each accepted step s by second differences,

      s^T B s = |r(x + s)|^2 - |r + J_r s|^2 + lambda^T (c(x + s) - c - J_c s),

  (:func:`curvature_update`; lambda: least-squares multipliers of the equalities and binding
  rows). Without B the steps along a curved constraint are the cost's Gauss-Newton steps and too
  long: to the nearest point of the unit circle from a feasible and an infeasible start, B = 0
  had not converged after 135 Jacobians (400 evaluations, 3e-4 away) and took 41; with B, 7 and
  12 (a scratch run of tests/model/optimization/test_constrained_least_squares.py's problem);

accepted by the ratio of the actual to the predicted decrease of the exact penalty

      phi(x) = |r(x)|^2 + mu |c^-(x)|,   |c^-|^2 = |e|^2 + |min(0, g)|^2          (3)

(N&W (15.24), the l2 norm), mu at least 2 |lambda| (phi is exact for mu > |lambda|, N&W Thm.
17.3) and raised so that the model's decrease is at least half of mu times its violation
decrease (N&W (18.36)). A rejected step that added violation gets one second-order correction
(N&W (18.20)): the normal step from x + d's violation with x's Jacobian. The damping lambda and
the Jacobian reuse (Broyden updates) are those of
:func:`hzd_cli.model.optimization.feasibility.solve_feasibility`.

Why not a quadratic penalty w |r|^2 + |c^-|^2 (the solver before): its minimizer violates the
constraints by O(w), and on AMBER2's former HIO problem the way back was long. Measured with
``hzd optimize --robot amber2 --subject data/subject11.csv --epsilon 10`` (w = 1e-4): the
penalty phase (24 Jacobians, 85 s) ended at cost 8.53 with RC8 and RC9-10 rows violated by
1.4e-3, whose linearization needed a step of 0.45 to satisfy (0.029 for the equalities alone, a
scratch check there); restoring them took 85 Jacobians (278 s) and raised the cost to 11.36.
"""

from __future__ import annotations

import logging
import time
from typing import Callable

import numpy as np
from scipy.optimize import OptimizeResult

from hzd_cli.model.optimization.feasibility import (
    box_rows,
    broyden_updates,
    largest_violation,
    linearized_step,
    model_violation,
    squared_violation,
)

log = logging.getLogger(__name__)

#: Working-set changes allowed in the QP (2) (each adds or drops one row).
QP_ITERATIONS = 200
#: Largest damping of the normal step (relative, as lambda): a Gauss-Newton step onto the constraints,
#: whose violation is second order in the tangential steps.
NORMAL_DAMPING = 1e-6
#: mu at least this times |lambda| (N&W Thm. 17.3: phi (3) is exact for mu > |lambda|).
PENALTY_FACTOR = 2.0
#: The model's decrease kept for the violation when mu is raised (N&W (18.36): 1 - rho).
PENALTY_SHARE = 0.5


def _null_space(A: np.ndarray, n: int) -> np.ndarray:
    """An orthonormal basis (n, k) of the null space of A (m, n) (relative rank tolerance 1e-10)."""
    if A.shape[0] == 0:
        return np.eye(n)
    _, s, Vt = np.linalg.svd(A)
    rank = int(np.sum(s > 1e-10 * max(s[0], 1e-300)))
    return Vt[rank:].T


def tangential_step(H: np.ndarray, f: np.ndarray, Je: np.ndarray, Jg: np.ndarray, b: np.ndarray) -> np.ndarray:
    """argmin 0.5 t^T H t + f^T t s.t. Je t = 0, Jg t >= b, from the feasible t = 0 (b <= 0).

    Primal active set (N&W Alg. 16.3): the working set starts with the rows where b = 0; each
    iteration minimizes on the working set's null space, moves to the first blocking row and
    adds it, or drops the row of most negative multiplier.

    Args:
        H: Positive definite Hessian (n, n). f: Gradient at t = 0 (n,).
        Je: Rows held at zero (m_e, n). Jg, b: Inequality rows (m_g, n) and their bounds (m_g,).
    """
    n = H.shape[0]
    t = np.zeros(n)
    working = np.flatnonzero(b >= 0.0)
    for _ in range(QP_ITERATIONS):
        A = np.vstack([Je, Jg[working]])
        Z = _null_space(A, n)
        grad = H @ t + f
        p = -Z @ np.linalg.solve(Z.T @ H @ Z, Z.T @ grad) if Z.shape[1] else np.zeros(n)
        if np.linalg.norm(p) <= 1e-12 * (1.0 + np.linalg.norm(t)):
            multipliers = np.linalg.lstsq(A.T, grad, rcond=None)[0][Je.shape[0]:]
            if multipliers.size == 0 or multipliers.min() >= -1e-12 * (1.0 + np.abs(grad).max()):
                return t
            working = np.delete(working, int(np.argmin(multipliers)))
            continue
        slope = Jg @ p
        blocking = np.flatnonzero(slope < -1e-14 * np.linalg.norm(p))
        blocking = np.setdiff1d(blocking, working)
        lengths = (b[blocking] - Jg[blocking] @ t) / slope[blocking]
        k = int(np.argmin(lengths)) if blocking.size else -1
        alpha = min(1.0, max(float(lengths[k]), 0.0)) if blocking.size else 1.0
        t = t + alpha * p
        if alpha < 1.0:
            working = np.append(working, blocking[k])
    return t


def multipliers(r: np.ndarray, Jr: np.ndarray, Je: np.ndarray, g: np.ndarray, Jg: np.ndarray,
                binding: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares multipliers of the equalities and of the inequalities with g <= ``binding``:
    grad |r|^2 + A^T lambda = 0 for A = [Je; Jg[binding rows]], singular values below 1e-6 of the
    largest dropped. Returns (lambda (m_e + k,), the binding rows' mask (m_g,))."""
    rows = g <= binding
    A = np.vstack([Je, Jg[rows]])
    if A.shape[0] == 0:
        return np.zeros(0), rows
    return np.linalg.lstsq(A.T, -2.0 * Jr.T @ r, rcond=1e-6)[0], rows


def curvature_update(B: np.ndarray, s: np.ndarray, curvature: float) -> np.ndarray:
    """B (n, n), positive semidefinite, after the step s (n,) along which the Lagrangian's curvature
    beyond Gauss-Newton was measured as ``curvature`` (~ s^T (true B) s): the update with
    s^T B+ s = max(curvature, 0) that keeps B positive semidefinite (the QP (2) needs H positive
    definite): BFGS with y = kappa B s / (s^T B s), i.e. B scaled along B s (N&W (6.19)); where B
    has next to no curvature along s, kappa - s^T B s along s alone."""
    kappa = max(float(curvature), 0.0)
    Bs = B @ s
    sBs = float(s @ Bs)
    if sBs <= 1e-8 * kappa or sBs <= 0.0:
        return B + (kappa - sBs) * np.outer(s, s) / float(s @ s) ** 2
    return B + (kappa / sBs - 1.0) * np.outer(Bs, Bs) / sBs


def composite_step(r, Jr, B, e, Je, g, Jg, damping: np.ndarray, normal_damping: np.ndarray) -> np.ndarray:
    """d = n + t (n,): the normal step (1) of :mod:`hzd_cli.model.optimization.feasibility` (with ``normal_damping``)
    and the tangential step (2) with the Hessian Jr^T Jr + B (``damping`` added)."""
    normal = linearized_step(e, Je, g, Jg, normal_damping)
    H = Jr.T @ Jr + B + np.diag(damping)
    f = Jr.T @ (r + Jr @ normal) + B @ normal
    return normal + tangential_step(H, f, Je, Jg, -np.maximum(0.0, g + Jg @ normal))


def predicted_decrease(r, Jr, B, e, Je, g, Jg, d: np.ndarray, mu: float) -> tuple[float, float]:
    """(the model's decrease of phi (3) for the step d, mu raised as N&W (18.36) where needed): the
    cost's model |r + J_r d|^2 + d^T B d and the linearized violation."""
    cost = float(r @ r) - float(np.sum((r + Jr @ d) ** 2)) - float(d @ B @ d)
    violation = np.sqrt(squared_violation(e, g)) - np.sqrt(model_violation(e, Je, g, Jg, d))
    if violation > 0.0:
        mu = max(mu, -cost / ((1.0 - PENALTY_SHARE) * violation))
    return cost + mu * violation, mu


def solve_constrained_least_squares(constraints: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
                                    jacobians: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
                                    objective: tuple[Callable[[np.ndarray], np.ndarray],
                                                     Callable[[np.ndarray], np.ndarray]],
                                    x0: np.ndarray, *, lower: np.ndarray | None = None,
                                    upper: np.ndarray | None = None, tolerance: float = 1e-8,
                                    max_evaluations: int = 200, label: str = "least squares", ftol: float = 1e-9,
                                    refresh: int = 1) -> OptimizeResult:
    """min |r(x)|^2 s.t. e(x) = 0, g(x) >= 0 inside the box [lower, upper] from x0 (module docstring).

    Args:
        constraints: x -> (e (m_e,), g (m_g,)). jacobians: x -> (J_e (m_e, n), J_g (m_g, n)).
        objective: (x -> r (m_r,), x -> J_r (m_r, n)); its Jacobian is taken at every step.
        tolerance: Largest violation max(|e|, -g) of a feasible point.
        max_evaluations: Limit on constraint evaluations (a Jacobian counts one).
        ftol: Stop at a feasible point when the model of phi (3) predicts a relative decrease below this.
        refresh: Accepted steps per Jacobian from ``jacobians`` (Broyden updates in between).

    Returns:
        scipy's OptimizeResult with x, success (feasible), message, nfev, njev, violation, seconds, cost.
    """
    n = x0.size
    box, box_jacobian = box_rows(n, lower, upper)

    def evaluate(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(residuals, equalities, inequalities with the box rows)."""
        e, g = constraints(x)
        return objective[0](x), e, np.concatenate([g, box(x)])

    t0 = time.perf_counter()
    x = np.asarray(x0, float).copy()
    r, e, g = evaluate(x)
    evaluations, njev, lam, mu, scale, B = 1, 0, 1e-3, 1.0, np.zeros(n), np.zeros((n, n))
    message, Je, Jg, age = "evaluation limit reached", None, None, refresh
    while evaluations < max_evaluations:
        fresh = age >= refresh
        if fresh and evaluations + 1 >= max_evaluations:
            break                       # no evaluation would be left for a step from a new Jacobian
        if fresh:
            Je, Jg = jacobians(x)
            njev, evaluations, age = njev + 1, evaluations + 1, 0
        Jr, Jg_box = objective[1](x), np.vstack([Jg, box_jacobian])
        scale = np.maximum(scale, np.sqrt(np.sum(Jr ** 2, axis=0) + np.sum(Je ** 2, axis=0) + np.sum(Jg ** 2, axis=0)))
        D2 = np.maximum(scale, 1e-8) ** 2
        lagrange, binding = multipliers(r, Jr, Je, g, Jg_box)
        mu = max(mu, PENALTY_FACTOR * float(np.linalg.norm(lagrange)))
        violation = np.sqrt(squared_violation(e, g))
        log.info(f"{label}: cost {r @ r:.6g}, violation {largest_violation(e, g):.2e}, damping {lam:.1e}, "
                 f"{'' if fresh else 'updated '}Jacobian {njev}, {time.perf_counter() - t0:.0f} s")
        accepted = False
        while evaluations < max_evaluations and lam < 1e12:
            d = composite_step(r, Jr, B, e, Je, g, Jg_box, lam * D2, min(lam, NORMAL_DAMPING) * D2)
            predicted, mu = predicted_decrease(r, Jr, B, e, Je, g, Jg_box, d, mu)
            phi = float(r @ r) + mu * violation
            if predicted <= ftol * phi and largest_violation(e, g) <= tolerance:
                message = f"the model of the cost on the constraints predicts a change below {ftol:g} relative"
                break
            x_new, r_new, e_new, g_new, used, phi_new = _try_step(evaluate, x, d, e, Je, g, Jg_box,
                                                                  min(lam, NORMAL_DAMPING) * D2, mu, violation, phi)
            evaluations += used
            ratio = (phi - phi_new) / predicted if predicted > 0.0 else -1.0
            if ratio > 1e-4:
                s = x_new - x
                c_change = np.concatenate([e_new - e - Je @ s, (g_new - g - Jg_box @ s)[binding]])
                beyond = float(r_new @ r_new - np.sum((r + Jr @ s) ** 2)) + float(lagrange @ c_change)
                B = curvature_update(B, s, beyond)
                if refresh > 1:
                    Je, Jg = broyden_updates(Je, Jg, s, e, e_new, g, g_new)
                lam = lam / 10.0 if ratio > 0.75 else lam
                x, r, e, g, accepted, age = x_new, r_new, e_new, g_new, True, age + 1
                break
            if not fresh:
                break                   # an updated Jacobian's step failed: take a new one first
            lam *= 4.0
        if message.startswith("the model"):
            break
        if not accepted and not fresh:
            age = refresh
            continue
        if not accepted:
            message = ("evaluation limit reached" if evaluations >= max_evaluations else
                       "no step lowers the exact penalty (3)")
            break
    worst = largest_violation(e, g)
    return OptimizeResult(x=x, success=worst <= tolerance, message=message, nfev=evaluations, njev=njev,
                          violation=worst, seconds=time.perf_counter() - t0, cost=float(r @ r))


def _try_step(evaluate, x, d, e, Je, g, Jg, damping, mu, violation, phi):
    """x + d, or its second-order correction where x + d did not lower phi (3) and added violation:
    x + d + s, s the normal step from x + d's violation with x's Jacobians (N&W (18.20)).

    Returns (x_new, r, e, g, evaluations, phi at x_new)."""
    r1, e1, g1 = evaluate(x + d)
    v1 = np.sqrt(squared_violation(e1, g1))
    phi1 = float(r1 @ r1) + mu * v1
    if phi1 < phi or v1 <= violation:
        return x + d, r1, e1, g1, 1, phi1
    d2 = d + linearized_step(e1, Je, g1, Jg, damping)
    r2, e2, g2 = evaluate(x + d2)
    phi2 = float(r2 @ r2) + mu * np.sqrt(squared_violation(e2, g2))
    return (x + d2, r2, e2, g2, 2, phi2) if phi2 < phi1 else (x + d, r1, e1, g1, 2, phi1)
