"""The protocol of a gait problem's reference (Zhao (52): the reference system a gait is fitted to)."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.initial_guess import Guess
from hzd_cli.model.outputs.gait import Gait


class Reference(Protocol):
    """A reference: its cost, the unconstrained gait it suggests and a start from nothing."""

    #: Name and equation of the cost, for reports.
    cost_label: str

    def cost(self, problem, z: np.ndarray) -> tuple[float, np.ndarray]:
        """The cost of the transcription's physical vector z and its gradient (n,)."""

    def template(self, system: HybridSystem) -> Gait:
        """The gait closest to the reference without constraints: outputs, walking functions, parameters."""

    def scratch(self, system: HybridSystem, template: Gait, fractions: list[np.ndarray]) -> Guess:
        """A start for the transcription from the reference alone (no simulation of a gait)."""
