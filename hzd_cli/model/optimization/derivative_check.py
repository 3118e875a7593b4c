"""Check a SparseNLP's gradient and Jacobian against central differences at one point.

The Jacobian is differenced by groups of columns that share no row (a greedy colouring of the
pattern, Curtis-Powell-Reid): one pair of constraint evaluations per group recovers every entry
of its columns, so a banded collocation Jacobian costs a few dozen evaluations instead of 2 n.
A row that changes although no column of the group has an entry in it reveals an entry missing
from the pattern; its column is then found by differencing that group's columns one by one.
The gradient is dense, so it is differenced column by column (2 n objective evaluations).

Used by tests of real problems: a wrong analytic derivative costs IPOPT iterations or
convergence long before it shows as a wrong answer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.optimization.sparse_nlp import SparseNLP, checked_structure

#: Central-difference step relative to max(1, |x_j|): eps^(1/3), which balances the
#: truncation error (step^2) against rounding (eps / step).
RELATIVE_STEP = float(np.finfo(float).eps ** (1.0 / 3.0))


@dataclass(frozen=True)
class DerivativeError:
    """The worst disagreement between an analytic derivative and its central difference.

    Attributes:
        error: |analytic - difference| / max(1, |difference|) (relative where the derivative
            is large, absolute where it is small).
        row: Constraint row, or None for the objective's gradient.
        col: Variable.
        analytic: The problem's value (0.0 for an entry outside its pattern).
        difference: The central difference.
        in_pattern: False if the entry is missing from jacobian_structure.
    """

    error: float
    row: int | None
    col: int
    analytic: float
    difference: float
    in_pattern: bool = True


def column_groups(rows: np.ndarray, cols: np.ndarray, m: int, n: int) -> list[np.ndarray]:
    """Columns in groups whose patterns share no row (greedy, in column order).

    Args:
        rows, cols: COO pattern (nnz,) of an m x n matrix.

    Returns:
        Groups of column indices; every column is in exactly one.
    """
    order = np.argsort(cols, kind="stable")
    starts = np.searchsorted(cols[order], np.arange(n + 1))
    used: list[np.ndarray] = []           # per group: which rows its columns occupy
    members: list[list[int]] = []
    for j in range(n):
        column_rows = rows[order[starts[j]:starts[j + 1]]]
        for group, occupied in enumerate(used):
            if not occupied[column_rows].any():
                break
        else:
            group = len(used)
            used.append(np.zeros(m, dtype=bool))
            members.append([])
        used[group][column_rows] = True
        members[group].append(j)
    return [np.array(group) for group in members]


def _relative(analytic: np.ndarray, difference: np.ndarray) -> np.ndarray:
    return np.abs(analytic - difference) / np.maximum(1.0, np.abs(difference))


def check_derivatives(nlp: SparseNLP, x: np.ndarray | None = None, *, gradient: bool = True,
                      relative_step: float = RELATIVE_STEP) -> DerivativeError:
    """Compare nlp.gradient and nlp.jacobian_values at x with central differences.

    Args:
        nlp: The problem.
        x: The point (n,), default nlp.x0.
        gradient: Also check the gradient (2 n objective evaluations).
        relative_step: Step of variable j is relative_step * max(1, |x_j|).

    Returns:
        The worst entry (error 0.0 at (None, 0) if every derivative agrees exactly).
    """
    x = np.array(nlp.x0 if x is None else x, dtype=float)
    rows, cols = checked_structure(nlp)
    steps = relative_step * np.maximum(1.0, np.abs(x))
    worst = DerivativeError(0.0, None, 0, 0.0, 0.0)

    def keep(candidate: DerivativeError) -> None:
        nonlocal worst
        if candidate.error > worst.error:
            worst = candidate

    def constraint_difference(direction: np.ndarray) -> np.ndarray:
        return (np.asarray(nlp.constraints(x + direction)) - np.asarray(nlp.constraints(x - direction))) / 2.0

    if nlp.m:
        values = np.asarray(nlp.jacobian_values(x), dtype=float)
        entry_col = np.full(nlp.m, -1)
        for group in column_groups(rows, cols, nlp.m, nlp.n):
            direction = np.zeros(nlp.n)
            direction[group] = steps[group]
            change = constraint_difference(direction)
            in_group = np.isin(cols, group)
            entry_col[:] = -1
            entry_col[rows[in_group]] = cols[in_group]
            analytic = np.zeros(nlp.m)
            analytic[rows[in_group]] = values[in_group]
            covered = entry_col >= 0
            difference = np.where(covered, change / steps[np.maximum(entry_col, 0)], 0.0)
            errors = _relative(analytic, difference)
            if covered.any():
                i = int(np.argmax(np.where(covered, errors, -1.0)))
                keep(DerivativeError(float(errors[i]), i, int(entry_col[i]), float(analytic[i]), float(difference[i])))
            moved = np.flatnonzero(~covered & (change != 0.0))
            if moved.size:
                # Rows outside the group's pattern moved: difference its columns one by one.
                for j in group:
                    single = np.zeros(nlp.n)
                    single[j] = steps[j]
                    derivative = constraint_difference(single)[moved] / steps[j]
                    k = int(np.argmax(np.abs(derivative)))
                    if derivative[k] != 0.0:
                        keep(DerivativeError(float(_relative(np.zeros(1), derivative[k:k + 1])[0]),
                                             int(moved[k]), int(j), 0.0, float(derivative[k]), in_pattern=False))
    if gradient:
        analytic = np.asarray(nlp.gradient(x), dtype=float)
        difference = np.empty(nlp.n)
        for j in range(nlp.n):
            step = np.zeros(nlp.n)
            step[j] = steps[j]
            difference[j] = (nlp.objective(x + step) - nlp.objective(x - step)) / (2.0 * steps[j])
        errors = _relative(analytic, difference)
        j = int(np.argmax(errors))
        keep(DerivativeError(float(errors[j]), None, j, float(analytic[j]), float(difference[j])))
    return worst
