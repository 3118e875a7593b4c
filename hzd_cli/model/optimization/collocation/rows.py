"""Constraint rows of an NLP with their bounds and their sparse Jacobian.

A problem evaluates its constraints as named :class:`RowGroup` objects, each with the
derivative blocks it has (dense blocks over index sets of the variables). The first
evaluation fixes the sparsity pattern; later ones must give the same blocks, so that the
solver's pattern stays valid (checked).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class RowGroup:
    """Rows of one named constraint family.

    Attributes:
        name: Family name as reported to the user (with the paper's label).
        values: Constraint values (r,).
        lower, upper: Bounds (r,) (equal for equalities).
        parts: Derivative blocks (rows (a,) within the group, columns (b,) of the physical
            variable vector, values): dense (a, b) blocks, d values[rows] / d z[cols] = block, or
            elementwise entries (a = b, values (a,)), d values[rows[e]] / d z[cols[e]] = values[e].
    """

    name: str
    values: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=list)

    @classmethod
    def equal(cls, name: str, values, target=0.0) -> "RowGroup":
        values = np.atleast_1d(np.asarray(values, dtype=float))
        bound = np.broadcast_to(np.asarray(target, dtype=float), values.shape).copy()
        return cls(name, values, bound, bound.copy())

    @classmethod
    def at_least(cls, name: str, values, lower=0.0) -> "RowGroup":
        values = np.atleast_1d(np.asarray(values, dtype=float))
        return cls(name, values, np.broadcast_to(np.asarray(lower, float), values.shape).copy(),
                   np.full(values.shape, np.inf))

    def derivative(self, rows, cols, block) -> "RowGroup":
        """Add the dense block d values[rows] / d z[cols] = block (a, b) (returns self)."""
        block = np.asarray(block, dtype=float)
        self.parts.append((rows, cols, block, True))
        return self

    def diagonal(self, rows, cols, values) -> "RowGroup":
        """Add entries d values[rows[e]] / d z[cols[e]] = values[e], elementwise (returns self)."""
        values = np.asarray(values, dtype=float)
        if values.shape != np.shape(rows):
            values = np.broadcast_to(values, np.shape(rows))
        self.parts.append((rows, cols, values, False))
        return self

    @property
    def equality(self) -> np.ndarray:
        return self.lower == self.upper


class Assembly:
    """The constraint vector, bounds and COO Jacobian of a list of row groups."""

    def __init__(self, groups: list[RowGroup]) -> None:
        self.names = [g.name for g in groups]
        self.sizes = [g.values.size for g in groups]
        offsets = np.cumsum([0] + self.sizes)
        self.offsets = offsets[:-1]
        self.m = int(offsets[-1])
        self.lower = np.concatenate([g.lower for g in groups]) if groups else np.zeros(0)
        self.upper = np.concatenate([g.upper for g in groups]) if groups else np.zeros(0)
        rows, cols = [], []
        for offset, g in zip(self.offsets, groups):
            for r, c, _, dense in g.parts:
                r = np.atleast_1d(np.asarray(r, dtype=np.int64)).ravel()
                c = np.atleast_1d(np.asarray(c, dtype=np.int64)).ravel()
                rows.append(offset + (np.repeat(r, c.size) if dense else r))
                cols.append(np.tile(c, r.size) if dense else c)
        self.rows = np.concatenate(rows) if rows else np.zeros(0, np.int64)
        self.cols = np.concatenate(cols) if cols else np.zeros(0, np.int64)
        self._sizes = [_entries(r, c, dense) for g in groups for r, c, _, dense in g.parts]

    def values(self, groups: list[RowGroup]) -> np.ndarray:
        return np.concatenate([g.values for g in groups]) if groups else np.zeros(0)

    def jacobian(self, groups: list[RowGroup]) -> np.ndarray:
        """Jacobian entries (nnz,) in the pattern (rows, cols) fixed at construction."""
        parts = [(v, size) for g in groups for (r, c, v, dense), size in zip(g.parts, self._sizes)] if groups else []
        if len(parts) != len(self._sizes):
            raise RuntimeError("the constraints' derivative pattern changed between evaluations")
        values = np.concatenate([np.ravel(v) for v, _ in parts]) if parts else np.zeros(0)
        if values.size != self.rows.size:
            raise RuntimeError("the constraints' derivative pattern changed between evaluations")
        return values

    def named(self, g: np.ndarray) -> dict[str, np.ndarray]:
        """Constraint values by family name."""
        return {n: g[o:o + s] for n, o, s in zip(self.names, self.offsets, self.sizes)}


def _entries(rows, cols, dense: bool) -> int:
    """Number of Jacobian entries of a part."""
    a, b = np.size(rows), np.size(cols)
    return a * b if dense else a
