"""Where an engine step's time parts from hzd's: what the step inherited, its strike, its flow.

Each engine step is replayed in hzd's own closed loop twice: from the engine's state just before
its opening strike, through hzd's impact (Ames (4): instantaneous and plastic), giving T_pre; and
from the engine's state ``settle`` after the strike, past MuJoCo's impact (milliseconds long, and
it may rebound), giving T_rest. With T_hzd hzd's own step and T the engine's:

* T_pre - T_hzd: what the step inherited, the engine's state at the strike being off hzd's orbit;
* T_rest - T_pre: the strike, the engine's impact against hzd's from the same state;
* T - T_rest: the flow, the engine's dynamics against hzd's from the same state after the strike
  (a wrong inertia in one of the two models shows here).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import SimulationError
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.validation.replay import ReplayRecord

#: Seconds after a strike from which hzd finishes the step: past MuJoCo's impact (1-2 ms) and the
#: rebounds it leaves (up to about 14 ms on Bolt, docs/validation.md).
SETTLE = 0.03


@dataclass(frozen=True)
class StepAttribution:
    """Per completed engine step k = 1..N, hzd's step from the engine's state [s] (N,), NaN where
    hzd's flow from it does not reach the step's end (or the step is shorter than ``settle``).

    Attributes:
        pre: From the engine's state just before the opening strike, through hzd's impact.
        rest: ``settle`` plus hzd's time from the engine's state ``settle`` after the strike.
    """

    pre: np.ndarray
    rest: np.ndarray


def attribute_steps(loop: ClosedLoop, record: ReplayRecord, settle: float = SETTLE,
                    tolerances: Tolerances = Tolerances()) -> StepAttribution:
    """hzd's steps from the engine's states (module docstring).

    The state before the strike is the strike's sample (read before MuJoCo resolves the contact), in
    the ending step's labels. The state after is the first sample at least ``settle`` later, in the new
    step's labels, with its domain's contacts brought to rest by Ames (4) (the engine's feet creep and
    sink a little; hzd's are held); it is flowed from the replay's domain at that sample, with the
    step's tau offset (Ames (15)) of the strike's configuration."""
    times = [s.time for s in record.strikes]
    pre, rest = np.full(max(len(times) - 1, 0), np.nan), np.full(max(len(times) - 1, 0), np.nan)
    simulator, n = Simulator(loop, tolerances), loop.n
    for k in range(1, len(times)):
        inside = np.flatnonzero(record.step == k)
        if inside.size == 0:
            continue
        before = _canonical(loop, record, inside[0], k - 1)
        x_plus = np.concatenate(loop.system.reset(len(loop.system) - 1, before[:n], before[n:])[:2])
        pre[k - 1] = _step_time(simulator, x_plus, None)
        later = inside[record.t[inside] >= times[k - 1] + settle]
        if later.size == 0:
            continue
        x, domain = _canonical(loop, record, later[0], k), int(record.domain[later[0]])
        held = plastic_impact(loop.robot, x[:n], x[n:], loop.system.domains[domain].contacts).v_plus
        remaining = _step_time(simulator, np.concatenate([x[:n], held]), domain, tau_start=loop.tau_start(x_plus))
        rest[k - 1] = record.t[later[0]] - times[k - 1] + remaining
    return StepAttribution(pre, rest)


def _step_time(simulator: Simulator, x: np.ndarray, domain: int | None, tau_start: float | None = None) -> float:
    """Seconds from x, a state in ``domain`` (None: the first), to the step's closing strike in hzd's
    closed loop (NaN where it fails)."""
    try:
        run = simulator.run(x, 1, domain=domain, start_with_reset=False, record=False, check=False,
                            tau_start=tau_start)
    except SimulationError:
        return float("nan")
    return float(run.segments[-1].t[-1])


def _canonical(loop: ClosedLoop, record: ReplayRecord, i: int, step: int) -> np.ndarray:
    """The engine's state at sample i (2 nq,) in the canonical labels of ``step`` (relabelled on odd steps)."""
    R = loop.robot.relabel if step % 2 == 1 else np.eye(loop.n)
    return np.concatenate([R @ record.q[i], R @ record.v[i]])
