"""A walk reduced to its steps: duration, hip advance and configuration at each foot strike.

The same three figures are taken from hzd's own simulation and from an engine's replay,
so that the two can be compared step by step. A step runs from one foot strike (its
impact) to the next; the configuration is the one just before the closing strike, in
canonical labels (Ames (8)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.robot.robot import Robot
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances


@dataclass(frozen=True)
class StepFigures:
    """Per step k = 1..N.

    Attributes:
        times: Duration of each step (N,) [s].
        lengths: Forward travel of the base (hip) over each step (N,) [m].
        pre_impact: Canonical configuration just before each step's closing strike (N, nq).
    """

    times: np.ndarray
    lengths: np.ndarray
    pre_impact: np.ndarray

    def __len__(self) -> int:
        return len(self.times)


def figures_of_strikes(robot: Robot, times: np.ndarray, configurations: np.ndarray) -> StepFigures:
    """Steps between consecutive strikes at ``times`` (N + 1,) [s] with the canonical configurations
    just before them (N + 1, nq); the first strike opens step 1."""
    x = configurations[:, robot.coordinate_index("base_x")]
    return StepFigures(np.diff(times), np.diff(x), configurations[1:])


def hzd_steps(loop: ClosedLoop, x0: np.ndarray, steps: int, tolerances: Tolerances = Tolerances()) -> StepFigures:
    """hzd's own simulation of the closed loop from x0 (2 nq,), a state on the last guard, as step figures.

    The admissibility checks are off: the reference is the rigid model's motion, whatever it is.
    """
    run = Simulator(loop, tolerances).run(x0, steps, record=False, check=False)
    n = loop.n
    ends = np.array(run.step_ends)[:, :n]
    times = np.concatenate([[0.0], np.cumsum(run.step_times())])
    return figures_of_strikes(loop.robot, times, np.vstack([x0[:n], ends]))
