"""Bounds on the walking functions' rates: the transients a gait problem does not see.

The damped walking functions (the CWF, Ames (9) y_H,2, and the ECWF, Zhao (26)) have a frequency
a2 and a decay rate a4, and the ECWF a forcing frequency a6 [rad/s, 1/s]. A gait problem holds the
functions only at points: the human-data cost at the data's samples, Theorem 1's rows at the impact,
a transcription's rows at its nodes. A transient much faster than those points are apart costs the
solver nothing, and can ask for torques and ground forces no robot has (docs/limits.md). So each
problem bounds the rates at about twice the fastest of the shipped subjects' fits.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.optimization.damped_limit import damped_indices
from hzd_cli.model.outputs.gait import Gait

#: The rate parameters of the damped walking functions.
RATES = ("a2", "a4", "a6")


def rate_bounds(template: Gait, limit: float) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) on the gait vector (:meth:`Gait.vector`): +-limit on each damped walking function's
    rates, none elsewhere."""
    size = template.vector().size
    lower, upper = np.full(size, -np.inf), np.full(size, np.inf)
    rates = damped_indices(template, RATES)
    lower[rates], upper[rates] = -limit, limit
    return lower, upper
