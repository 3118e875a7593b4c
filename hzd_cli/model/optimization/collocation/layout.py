"""Where each decision variable of a transcribed gait lives in the NLP's vector.

Variables are named blocks of fixed shape (e.g. the configurations of one domain's
collocation points, ``(points, nv)``); the NLP solver sees one flat vector of scaled
values x = value / scale, so that every variable is of order one (IPOPT scales the
constraints, not the variables).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Block:
    """One named block: ``size`` entries from ``start``, reshaped to ``shape``."""

    name: str
    start: int
    shape: tuple[int, ...]

    @property
    def size(self) -> int:
        return int(np.prod(self.shape)) if self.shape else 1

    @property
    def indices(self) -> np.ndarray:
        """Indices in the flat vector, shaped like the block."""
        return np.arange(self.start, self.start + self.size).reshape(self.shape)


class VariableLayout:
    """An ordered set of blocks with per-entry scales and bounds (physical units)."""

    def __init__(self) -> None:
        self.blocks: dict[str, Block] = {}
        self._scale: list[np.ndarray] = []
        self._lower: list[np.ndarray] = []
        self._upper: list[np.ndarray] = []
        self.size = 0

    def add(self, name: str, shape: tuple[int, ...], scale: float | np.ndarray = 1.0,
            lower: float | np.ndarray = -np.inf, upper: float | np.ndarray = np.inf) -> Block:
        """Append a block; ``scale``, ``lower``, ``upper`` broadcast to its shape (physical units)."""
        if name in self.blocks:
            raise ValueError(f"variable block {name!r} declared twice")
        block = Block(name, self.size, tuple(shape))
        self.blocks[name] = block
        for store, value in ((self._scale, scale), (self._lower, lower), (self._upper, upper)):
            store.append(np.broadcast_to(np.asarray(value, dtype=float), block.shape).ravel().copy())
        self.size += block.size
        return block

    def __getitem__(self, name: str) -> Block:
        return self.blocks[name]

    def __contains__(self, name: str) -> bool:
        return name in self.blocks

    @property
    def scale(self) -> np.ndarray:
        """Scale of every entry (n,): physical value = scale * solver value."""
        return np.concatenate(self._scale) if self._scale else np.zeros(0)

    @property
    def lower(self) -> np.ndarray:
        return np.concatenate(self._lower) if self._lower else np.zeros(0)

    @property
    def upper(self) -> np.ndarray:
        return np.concatenate(self._upper) if self._upper else np.zeros(0)

    def rescale(self, name: str, scale: np.ndarray) -> None:
        """Set a block's scales (broadcast to its shape), e.g. from the magnitudes of a start."""
        block = self.blocks[name]
        k = list(self.blocks).index(name)
        self._scale[k] = np.broadcast_to(np.asarray(scale, dtype=float), block.shape).ravel().copy()

    def values(self, z: np.ndarray, name: str) -> np.ndarray:
        """A block of the physical vector z, in its shape (a view)."""
        block = self.blocks[name]
        return z[block.start:block.start + block.size].reshape(block.shape)

    def pack(self, blocks: dict[str, np.ndarray]) -> np.ndarray:
        """The physical vector (n,) from a value for every block."""
        z = np.empty(self.size)
        missing = [name for name in self.blocks if name not in blocks]
        if missing:
            raise ValueError(f"no value for variable block {missing[0]!r}")
        for name, block in self.blocks.items():
            z[block.start:block.start + block.size] = np.broadcast_to(blocks[name], block.shape).ravel()
        return z
