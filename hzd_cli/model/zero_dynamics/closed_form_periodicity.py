"""The restricted Poincare map's conditions as optimization rows, with their exact derivatives.

Of a gait with one degree of under-actuation (Ames 2011 Sect. 6; Westervelt et al. 2003), the
restricted map zeta- -> delta^2 zeta- + W (:mod:`hzd_cli.model.zero_dynamics.hybrid_zero_dynamics`)
gives one equality and two inequalities of Theorem 1's problem:

* periodicity: ((1 - delta^2) zeta- - W) / zeta- = 0;
* exponential stability of the restricted map: 1 - delta^2 - MARGIN >= 0;
* completion (the robot does not fall back): zeta_min / zeta- - MARGIN >= 0,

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
    n_inequalities = 2

    def __init__(self, zero_dynamics: HybridZeroDynamics) -> None:
        self.zero_dynamics = zero_dynamics
        self._cache: OrderedDict[bytes, RestrictedPoincare] = OrderedDict()
        self._derivatives: OrderedDict[bytes, RestrictedMapSensitivity] = OrderedDict()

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
        """(1 - delta^2 - MARGIN, zeta_min / zeta- - MARGIN), non-negative where feasible (2,)."""
        r = self._map(gait, point)
        return np.array([1.0 - r.eigenvalue - self.MARGIN, r.zeta_min / r.zeta_minus - self.MARGIN])

    def residual_jacobian(self, gait: Gait, point: PHZDPoint, sensitivity: PHZDSensitivity) -> np.ndarray:
        """d residual/dx = -2 delta d delta - dW / zeta- + W d zeta- / zeta-^2 (n,), with the point's sensitivity."""
        r, d = self._map(gait, point), self._map_derivatives(gait, point, sensitivity)
        return -2.0 * r.delta * d.delta - d.work / r.zeta_minus + r.work * d.zeta_minus / r.zeta_minus**2

    def inequality_jacobian(self, gait: Gait, point: PHZDPoint, sensitivity: PHZDSensitivity) -> np.ndarray:
        """d inequalities/dx (2, n)."""
        r, d = self._map(gait, point), self._map_derivatives(gait, point, sensitivity)
        completion = d.zeta_min / r.zeta_minus - r.zeta_min * d.zeta_minus / r.zeta_minus**2
        return np.stack([-2.0 * r.delta * d.delta, completion])
