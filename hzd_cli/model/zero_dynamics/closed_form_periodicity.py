"""The restricted Poincare map's conditions as optimization rows, with their exact derivatives.

Of a gait with one degree of under-actuation (Ames 2011 Sect. 6; Westervelt et al. 2003), the
restricted map zeta- -> delta^2 zeta- + W (:mod:`hzd_cli.model.zero_dynamics.hybrid_zero_dynamics`)
gives one equality and two inequalities of Theorem 1's problem:

* periodicity: ((1 - delta^2) zeta- - W) / zeta- = 0;
* exponential stability of the restricted map: 1 - delta^2 - MARGIN >= 0;
* completion (the robot does not fall back): zeta_min / zeta- - MARGIN >= 0;
* optionally the step's time: 1 - T / T_max >= 0, with T the map's duration (tau is the hip's travel
  over v_hip: a hip that nearly stops mid-step meets the rows above with a step several times the
  human's),

and their x-derivatives by the quotient rule from
:func:`~hzd_cli.model.zero_dynamics.restricted_map_sensitivity.restricted_map_sensitivity`.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.recent_values import recent_value
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import HybridZeroDynamics, RestrictedPoincare
from hzd_cli.model.zero_dynamics.phzd import PHZDPoint
from hzd_cli.model.zero_dynamics.phzd_sensitivity import PHZDSensitivity
from hzd_cli.model.zero_dynamics.restricted_map_sensitivity import (
    RestrictedMapSensitivity,
    restricted_map_sensitivity,
)

#: Parameter vectors whose maps (and derivatives) are kept: the equalities and inequalities share them.
CACHE_SIZE = 64


class ClosedFormPeriodicity:
    """Periodicity, stability and completion of the step as optimization constraints (module docstring)."""

    MARGIN = 1e-3

    def __init__(self, zero_dynamics: HybridZeroDynamics, max_duration: float | None = None) -> None:
        """Args: max_duration: T_max [s] of the step-time row, or None for no such row. The row is posed only
        while ``time_row`` is set: a solver imposes it where a solution without it is too slow, since at
        starts where the hip stops (T infinite) it has no gradient to follow."""
        self.zero_dynamics = zero_dynamics
        self.max_duration = max_duration
        self.time_row = False
        self._cache: OrderedDict[bytes, RestrictedPoincare] = OrderedDict()
        self._derivatives: OrderedDict[bytes, RestrictedMapSensitivity] = OrderedDict()

    @property
    def timed(self) -> bool:
        """Whether the step-time row is posed."""
        return self.time_row and self.max_duration is not None

    @property
    def inequality_names(self) -> list[str]:
        """One name per row of :meth:`inequalities`, for a solver's report of what is violated."""
        return ["restricted map contracts (1 - delta^2 > 0)", "the step completes (zeta_min > 0)"] + (
            [f"the step lasts at most {self.max_duration:.3f} s"] if self.timed else [])

    @property
    def n_inequalities(self) -> int:
        return len(self.inequality_names)

    def too_slow(self, gait: Gait, point: PHZDPoint) -> bool:
        """Whether the step lasts longer than max_duration (False without a bound)."""
        return self.max_duration is not None and not self._map(gait, point).duration <= self.max_duration

    def _map(self, gait: Gait, point: PHZDPoint) -> RestrictedPoincare:
        """The restricted map, memoized on the gait's parameters (equalities and inequalities share it)."""
        return recent_value(self._cache, gait.vector().tobytes(),
                            lambda: self.zero_dynamics.restricted_map(gait, point), CACHE_SIZE)

    def _map_derivatives(self, gait: Gait, point: PHZDPoint, sensitivity: PHZDSensitivity) -> RestrictedMapSensitivity:
        """d(delta, W, zeta-, zeta_min)/dx at the gait, memoized like the map."""
        return recent_value(self._derivatives, gait.vector().tobytes(),
                            lambda: restricted_map_sensitivity(self.zero_dynamics, gait, point,
                                                               self._map(gait, point), sensitivity), CACHE_SIZE)

    def residual(self, gait: Gait, point: PHZDPoint) -> float:
        """The periodicity equality (1 - delta^2) - W / zeta- [1]."""
        r = self._map(gait, point)
        return r.periodicity / r.zeta_minus

    def inequalities(self, gait: Gait, point: PHZDPoint) -> np.ndarray:
        """(1 - delta^2 - MARGIN, zeta_min / zeta- - MARGIN[, 1 - T / T_max]), non-negative where feasible."""
        r = self._map(gait, point)
        rows = [1.0 - r.eigenvalue - self.MARGIN, r.zeta_min / r.zeta_minus - self.MARGIN]
        if self.timed:                  # T is infinite where the hip stops
            rows.append(1.0 - min(r.duration, 1e3 * self.max_duration) / self.max_duration)
        return np.array(rows)

    def residual_jacobian(self, gait: Gait, point: PHZDPoint, sensitivity: PHZDSensitivity) -> np.ndarray:
        """d residual/dx = -2 delta d delta - dW / zeta- + W d zeta- / zeta-^2 (n,), with the point's sensitivity."""
        r, d = self._map(gait, point), self._map_derivatives(gait, point, sensitivity)
        return -2.0 * r.delta * d.delta - d.work / r.zeta_minus + r.work * d.zeta_minus / r.zeta_minus**2

    def inequality_jacobian(self, gait: Gait, point: PHZDPoint, sensitivity: PHZDSensitivity) -> np.ndarray:
        """d inequalities/dx (n_inequalities, n); the step-time row's derivative is 0 where the hip stops."""
        r, d = self._map(gait, point), self._map_derivatives(gait, point, sensitivity)
        completion = d.zeta_min / r.zeta_minus - r.zeta_min * d.zeta_minus / r.zeta_minus**2
        rows = [-2.0 * r.delta * d.delta, completion]
        if self.timed:
            rows.append(-d.duration / self.max_duration)
        return np.stack(rows)
