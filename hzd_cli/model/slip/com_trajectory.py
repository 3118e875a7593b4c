"""The centre-of-mass trajectory of a SLIP gait's step, touch-down to touch-down: Zhao Sect. II-B, Fig. 5.

Zhao's SLIP-inspired design tracks this path with the robot's centre of mass, in Zhao's
domain order: double support from the stance leg's touch-down (its foot at x = 0) until the
trailing leg lifts off, then single support until the next touch-down. The gait's
fixed-point step (:mod:`~hzd_cli.model.slip.gait`) starts at VLO, so it is integrated again
from its touch-down state, shifted so that the new stance foot is at x = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.domains import (
    DOUBLE,
    SINGLE,
    Phase,
    double_support,
    single_support,
    touchdown_foot,
)
from hzd_cli.model.slip.gait import SlipGait


@dataclass
class ComTrajectory:
    """Centre-of-mass path of one step, touch-down to touch-down (Zhao's domain order).

    t = 0 at the touch-down of the stance leg, whose foot is at x = 0; double support until
    the trailing leg lifts off at ``liftoff_time``, single support until the next touch-down
    at ``step_time``. Arrays (n,): t [s], x, z [m], xdot, zdot [m/s], phase (domain names).
    """

    t: np.ndarray
    x: np.ndarray
    z: np.ndarray
    xdot: np.ndarray
    zdot: np.ndarray
    phase: np.ndarray
    liftoff_time: float
    step_time: float
    feet: tuple[float, float]


def step_from_touchdown(gait: SlipGait, tol: Tolerances) -> list[Phase]:
    """The fixed point's step starting at touch-down: double support, then single support to touch-down."""
    td = gait.phases[0].end.copy()
    foot = touchdown_foot(gait.model, td)
    td[0] -= foot
    double = double_support(gait.model, -gait.step_length, 0.0, td, 0.0, tol)
    single = single_support(gait.model, 0.0, double.end, double.t1, tol, until="touchdown")
    return [double, single]


def com_trajectory(gait: SlipGait, tol: Tolerances, rate: float) -> ComTrajectory:
    """Sample the step from touch-down at ``rate`` [Hz] (t = k / rate and the final touch-down)."""
    double, single = step_from_touchdown(gait, tol)
    t = np.arange(0.0, single.t1, 1.0 / rate)
    t = np.append(t[t < single.t1 - 1e-12], single.t1)
    in_double = t < double.t1
    states = np.empty((4, t.size))
    states[:, in_double] = double.solution(t[in_double])
    states[:, ~in_double] = single.solution(t[~in_double])
    states[:, -1] = single.end
    phase = np.where(in_double, DOUBLE, SINGLE)
    return ComTrajectory(t, *states, phase, double.t1, single.t1, (-gait.step_length, 0.0))
