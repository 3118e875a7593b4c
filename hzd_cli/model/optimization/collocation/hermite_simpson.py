"""Hermite-Simpson collocation of a second-order system, in separated form.

A domain of duration T is cut into K intervals of lengths h_j = T f_j (fractions f_j summing
to one: uniform, or graded to be finest where an impact starts the domain and the outputs'
transients are fastest); each interval has its ends and its midpoint as collocation points
(2 K + 1 points, midpoints at odd indices), and
at every point the configuration q, velocity v and acceleration a are variables. On
interval j (points L = 2 j, M = 2 j + 1, R = 2 j + 2) the defects are

    Simpson:   q_R - q_L - h/6 (v_L + 4 v_M + v_R) = 0,   v_R - v_L - h/6 (a_L + 4 a_M + a_R) = 0,
    Hermite:   q_M - (q_L + q_R)/2 - h/8 (v_L - v_R) = 0,  v_M - (v_L + v_R)/2 - h/8 (a_L - a_R) = 0,

the cubic Hermite interpolant of (q, v) through the interval's ends matched at the midpoint,
and Simpson's rule for its integral: fourth-order accurate in h, which keeps the
acceleration-level contact constraints from drifting between the points where they are imposed.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.optimization.collocation.rows import RowGroup

#: (name, state, rate, weights of (L, M, R) for the state, weights of (L, M, R) for the rate times h)
DEFECTS = (
    ("Simpson", "q", "v", (-1.0, 0.0, 1.0), (-1.0 / 6.0, -4.0 / 6.0, -1.0 / 6.0)),
    ("Simpson", "v", "a", (-1.0, 0.0, 1.0), (-1.0 / 6.0, -4.0 / 6.0, -1.0 / 6.0)),
    ("Hermite", "q", "v", (-0.5, 1.0, -0.5), (-1.0 / 8.0, 0.0, 1.0 / 8.0)),
    ("Hermite", "v", "a", (-0.5, 1.0, -0.5), (-1.0 / 8.0, 0.0, 1.0 / 8.0)),
)


def points(intervals: int) -> int:
    """Number of collocation points of ``intervals`` intervals (ends and midpoints)."""
    return 2 * intervals + 1


def interval_fractions(intervals: int, first: float = 1.0, last: float = 1.0) -> np.ndarray:
    """Interval lengths as fractions of the domain (K,): uniform, but the first (last) intervals
    shorter, from ``first`` (``last``) times the others' length back to it over about two
    intervals (1: uniform)."""
    k = np.arange(intervals)
    w = (1.0 - (1.0 - first) * np.exp(-k / 1.5)) * (1.0 - (1.0 - last) * np.exp(-k[::-1] / 1.5))
    return w / w.sum()


def point_fractions(fractions: np.ndarray) -> np.ndarray:
    """The collocation points' fractions of the domain (2 K + 1,): interval ends and midpoints."""
    ends = np.concatenate([[0.0], np.cumsum(fractions)])
    ends[-1] = 1.0
    out = np.empty(2 * fractions.size + 1)
    out[0::2], out[1::2] = ends, 0.5 * (ends[:-1] + ends[1:])
    return out


def defects(name: str, values: dict[str, np.ndarray], index: dict[str, np.ndarray], duration: float,
            duration_index: int, fractions: np.ndarray) -> RowGroup:
    """The defects of one domain and their derivatives.

    Args:
        name: Row group name.
        values: ``q``, ``v``, ``a`` at the points, each (2 K + 1, nv).
        index: The variables' indices, same keys and shapes.
        duration: T [s].
        duration_index: Index of T.
        fractions: The intervals' fractions of T (K,).

    Returns:
        Rows ordered (interval, defect, coordinate): 4 nv K rows.
    """
    P, nv = values["q"].shape
    K = (P - 1) // 2
    h = duration * fractions[:, None]
    L, M, R = np.arange(0, P - 1, 2), np.arange(1, P, 2), np.arange(2, P, 2)
    residual = np.empty((K, len(DEFECTS), nv))
    group_rows = np.arange(K * len(DEFECTS) * nv).reshape(K, len(DEFECTS), nv)
    group = RowGroup.equal(name, np.zeros(K * len(DEFECTS) * nv))
    for d, (_, state, rate, ws, wr) in enumerate(DEFECTS):
        x, dx = values[state], values[rate]
        rate_sum = wr[0] * dx[L] + wr[1] * dx[M] + wr[2] * dx[R]
        residual[:, d] = ws[0] * x[L] + ws[1] * x[M] + ws[2] * x[R] + h * rate_sum
        rows = group_rows[:, d]
        for points_, w_state, w_rate in zip((L, M, R), ws, wr):
            if w_state:
                group.diagonal(rows, index[state][points_], w_state)
            if w_rate:
                group.diagonal(rows, index[rate][points_], np.broadcast_to(h * w_rate, rows.shape))
        group.diagonal(rows, np.full(rows.shape, duration_index), rate_sum * fractions[:, None])
    group.values = residual.ravel()
    return group
