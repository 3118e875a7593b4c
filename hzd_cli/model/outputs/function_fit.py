"""Least-squares fit of one walking function to one output's samples, Ames (12).

The CWF and ECWF are linear in (a1, a3, a5[, a7]) once the frequencies and the decay
rate are fixed. The fit therefore (1) scans a grid of the nonlinear parameters, solving
the linear least-squares problem at each grid point (variable projection), (2) refines
the best distinct grid points and a seeded set of random starts with the
Levenberg-Marquardt solver on all parameters with the analytic Jacobian, and
(3) keeps the best. The same seed gives the same result.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from hzd_cli.model.outputs.walking_functions import CWF, ECWF, WalkingFunction

#: Ranges of the nonlinear parameters scanned by the fit: frequencies a2, a6 in [rad/s],
#: decay rate a4 in [1/s] (negative: growing). Human steps last about 0.4-0.7 s.
FREQUENCY_RANGE = (0.5, 25.0)
DECAY_RANGE = (-8.0, 16.0)
#: A refined parameter beyond this magnitude means two terms cancel (a degenerate fit).
MAX_PARAMETER = 1e3
#: Samples spanning less than this (relative to their magnitude) are a constant.
CONSTANT_SPAN = 1e-12


@dataclass(frozen=True)
class FunctionFit:
    """Result of one fit.

    Attributes:
        params: Best parameters, shape (n_params,).
        sse: Sum of squared residuals sum_k (y^d - y^H)^2.
        starts: Number of local refinements run.
    """

    params: np.ndarray
    sse: float
    starts: int


def fit_function(fn: WalkingFunction, t: np.ndarray, y: np.ndarray, *, seed: int = 0,
                 starts: int = 8, grid: int = 600) -> FunctionFit:
    """Fit ``fn`` to samples ``y`` (K,) at times ``t`` (K,) [s] by least squares.

    Args:
        fn: Walking function.
        t: Sample times, shape (K,), K > fn.n_params.
        y: Samples, shape (K,).
        seed: Seed of the random starts.
        starts: Number of local refinements (best grid points plus random starts).
        grid: Total number of grid points of the nonlinear parameters (about).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if not fn.nonlinear_index:
        basis = fn.linear_basis(t, np.empty(0))
        coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
        r = basis @ coef - y
        return FunctionFit(fn.assemble(np.empty(0), coef), float(r @ r), 0)
    if np.ptp(y) <= CONSTANT_SPAN * max(1.0, float(np.max(np.abs(y)))):
        return FunctionFit(_constant(fn, t, float(np.mean(y))), 0.0, 0)
    candidates = _grid_candidates(fn, t, y, grid, max(1, starts // 2))
    rng = np.random.default_rng(seed)
    lo, hi = _nonlinear_bounds(fn)
    while len(candidates) < starts:
        nl = rng.uniform(lo, hi)
        candidates.append(fn.assemble(nl, _linear_solve(fn, t, y, nl)[0]))
    if isinstance(fn, ECWF):
        cwf_fit = fit_function(CWF(), t, y, seed=seed, starts=starts, grid=grid)
        for a6 in (FREQUENCY_RANGE[0] * 4, 2 * np.pi / max(t[-1], 1e-3), 15.0):
            a = cwf_fit.params
            candidates.append(np.array([a[0], a[1], a[2], a[3], 0.0, a6, a[4]]))
    best = None
    for a0 in candidates:
        a = _refine(fn, t, y, a0)
        r = fn.value(t, a) - y
        sse = float(r @ r)
        if best is None or sse < best[1]:
            best = (a, sse)
    return FunctionFit(_canonical(fn, best[0]), best[1], len(candidates))


def _constant(fn: WalkingFunction, t: np.ndarray, value: float) -> np.ndarray:
    """The constant ``value`` (e.g. Zhao's upright torso reference): every term that varies
    vanishes, and the frequencies and decay rate, which then do not change the function, are
    one period over the samples (a decaying exp(-a4 t), so that the sensitivities to a1, a3
    stay below one; every decay rate fits, and a growing one would amplify
    any later change of a1, a3 by exp(|a4| t))."""
    rate = 2.0 * np.pi / max(float(t[-1] - t[0]), 1e-3)
    nl = np.full(len(fn.nonlinear_index), rate)
    basis_size = fn.linear_basis(t[:1], nl).shape[-1]
    return fn.assemble(nl, np.r_[np.zeros(basis_size - 1), value])


def _nonlinear_bounds(fn: WalkingFunction) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = [], []
    for i in fn.nonlinear_index:
        rng = DECAY_RANGE if fn.param_names[i] == "a4" else FREQUENCY_RANGE
        lo.append(rng[0])
        hi.append(rng[1])
    return np.array(lo), np.array(hi)


def _linear_solve(fn: WalkingFunction, t: np.ndarray, y: np.ndarray, nl: np.ndarray) -> tuple[np.ndarray, float]:
    basis = fn.linear_basis(t, nl)
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    r = basis @ coef - y
    return coef, float(r @ r)


def _grid_candidates(fn: WalkingFunction, t: np.ndarray, y: np.ndarray, grid: int, keep: int) -> list[np.ndarray]:
    """Best distinct grid points of the variable-projection residual."""
    lo, hi = _nonlinear_bounds(fn)
    per_axis = max(3, int(round(grid ** (1.0 / len(lo)))))
    axes = [np.linspace(a, b, per_axis) for a, b in zip(lo, hi)]
    points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))
    basis = fn.linear_basis(t, points.T[..., None])              # (P, K, n_linear)
    coef = np.einsum("pnk,k->pn", np.linalg.pinv(basis), y)
    resid = np.einsum("pkn,pn->pk", basis, coef) - y
    sse = np.einsum("pk,pk->p", resid, resid)
    order = np.argsort(sse)
    chosen: list[np.ndarray] = []
    span = hi - lo
    for idx in order:
        p = points[idx]
        if all(np.max(np.abs(p - q) / span) > 0.15 for q in chosen):
            chosen.append(p)
        if len(chosen) == keep:
            break
    return [fn.assemble(p, _linear_solve(fn, t, y, p)[0]) for p in chosen]


def _refine(fn: WalkingFunction, t: np.ndarray, y: np.ndarray, a0: np.ndarray) -> np.ndarray:
    """Levenberg-Marquardt (MINPACK) from ``a0``; returns ``a0`` if it diverges."""
    sol = least_squares(lambda a: fn.value(t, a) - y, a0, jac=lambda a: fn.gradient(t, a),
                        method="lm", xtol=1e-10, ftol=1e-10, gtol=1e-10)
    if not np.all(np.isfinite(sol.x)) or np.max(np.abs(sol.x)) > MAX_PARAMETER:
        return a0
    return sol.x


def _canonical(fn: WalkingFunction, a: np.ndarray) -> np.ndarray:
    """Sign convention: frequencies non-negative (a2 -> -a2 with a3 -> -a3 is the same function)."""
    a = a.copy()
    if fn.name in ("cwf", "ecwf") and a[1] < 0:
        a[1], a[2] = -a[1], -a[2]
    return a
