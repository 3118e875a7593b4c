"""The two domains of SLIP walking, their transitions and their integration: Zhao Ex. 4/8, Fig. 5.

Two domains (Zhao's order): ``double_support`` (post-impact) and ``single_support``
(pre-impact). Transitions:

* touch-down: in single support, the swing leg lands when the mass descends through the
  height r0 sin(alpha_TD), at the fixed touch-down angle alpha_TD to the ground ahead of
  the mass; the new foot is at x + r0 cos(alpha_TD) (:func:`touchdown_foot`). The leg
  lands unloaded (length r0), so there is no impact and no loss: energy is conserved
  along the whole gait (:func:`phase_energies` shows it);
* lift-off: in double support, the trailing leg leaves the ground when its length returns
  to r0 (its spring force falls to zero).

Any other event (the mass taking off, falling back, the leading leg lifting first) is a
failure: the walk is not a SLIP walk, and :func:`integrate_phase` raises. Events are
located by ``solve_ivp`` (DOP853) on its dense output with a bracketing root finder
(|t - t_event| ~ 1e-15 s on the interpolant, whose error is ~ the tolerances).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from hzd_cli.errors import SimulationError
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.model import SlipModel

#: Integrator settings (DOP853): rtol, atol, and the longest a domain may last [s] before it fails.
TOLERANCES = Tolerances(rtol=1e-11, atol=1e-12, max_domain_time=5.0)
SINGLE, DOUBLE = "single_support", "double_support"


@dataclass
class Phase:
    """One integrated domain.

    Attributes:
        domain: ``single_support`` or ``double_support``.
        feet: x of the feet on the ground [m] (trailing first).
        t0, t1: Start and end time [s].
        start, end: State (4,) at t0 and at the ending event.
        event: Name of the event that ended it.
        solution: Dense output of the integrator on [t0, t1].
    """

    domain: str
    feet: tuple[float, ...]
    t0: float
    t1: float
    start: np.ndarray
    end: np.ndarray
    event: str
    solution: Callable[[np.ndarray], np.ndarray]


#: An event: name, g(s) (zero at the event), direction of the crossing, failure message or None.
Event = tuple[str, Callable[[np.ndarray], float], int, str | None]


def touchdown_event(model: SlipModel, message: str | None = None) -> Event:
    """The mass descends through r0 sin(alpha_TD) (the swing leg lands)."""
    h = model.touchdown_height
    return ("touchdown", lambda s: s[1] - h, -1, message)


def liftoff_event(model: SlipModel, foot: float, name: str, message: str | None = None) -> Event:
    """The leg at ``foot`` lengthens through r0 (its spring force reaches zero)."""
    return (name, lambda s: model.leg_length(s, foot) - model.rest_length, 1, message)


def over_event(x: float, name: str) -> Event:
    """The mass passes x forward (VLO over a foot, or the mid-point of the feet)."""
    return (name, lambda s: s[0] - x, 1, None)


def falls_back_event() -> Event:
    """The forward velocity reaches zero: the mass stops and falls back."""
    return ("falls_back", lambda s: s[2], -1, "the forward velocity reaches zero: the mass falls back")


def integrate_phase(model: SlipModel, domain: str, feet: tuple[float, ...], s0: np.ndarray, t0: float,
                    events: list[Event], tol: Tolerances) -> Phase:
    """Integrate one domain until the first event; a failure event raises.

    Raises:
        SimulationError: a failure event fired, or none within ``tol.max_domain_time``.
    """
    def wrap(g: Callable[[np.ndarray], float], direction: int) -> Callable:
        fun = lambda t, s, feet: g(s)  # noqa: E731
        fun.terminal, fun.direction = True, direction
        return fun

    sol = solve_ivp(model.rhs, (t0, t0 + tol.max_domain_time), np.asarray(s0, float), method="DOP853",
                    rtol=tol.rtol, atol=tol.atol, args=(feet,), dense_output=True,
                    events=[wrap(g, d) for _, g, d, _ in events])
    fired = [i for i, te in enumerate(sol.t_events) if len(te)]
    if not fired:
        raise SimulationError(f"no event within {tol.max_domain_time:g} s", step=0, time=t0, domain=domain,
                              reason="timeout")
    i = min(fired, key=lambda j: sol.t_events[j][0])
    name, _, _, failure = events[i]
    t1, s1 = float(sol.t_events[i][0]), np.asarray(sol.y_events[i][0], float)
    if failure is not None:
        raise SimulationError(failure, step=0, time=t1, domain=domain, reason=name)
    return Phase(domain, feet, t0, t1, np.asarray(s0, float), s1, name, sol.sol)


def single_support(model: SlipModel, foot: float, s0: np.ndarray, t0: float, tol: Tolerances,
                   until: str) -> Phase:
    """Single support on ``foot`` until ``touchdown`` or until ``vlo`` (the mass over the foot)."""
    flight = "the stance leg reaches its rest length before touch-down: the mass takes off (running, not walking)"
    events = [liftoff_event(model, foot, "stance_liftoff", flight), falls_back_event()]
    if until == "vlo":
        events += [over_event(foot, "vlo"),
                   touchdown_event(model, "the swing leg touches down before the mass passes over the stance foot")]
    else:
        events.append(touchdown_event(model))
    return integrate_phase(model, SINGLE, (foot,), s0, t0, events, tol)


def double_support(model: SlipModel, trailing: float, leading: float, s0: np.ndarray, t0: float,
                   tol: Tolerances) -> Phase:
    """Double support on (trailing, leading) until the trailing leg lifts off."""
    events = [liftoff_event(model, trailing, "liftoff"),
              liftoff_event(model, leading, "leading_liftoff", "the leading leg reaches its rest length before "
                            "the trailing leg lifts off"), falls_back_event()]
    return integrate_phase(model, DOUBLE, (trailing, leading), s0, t0, events, tol)


def touchdown_foot(model: SlipModel, s: np.ndarray) -> float:
    """x [m] of the swing foot landing at alpha_TD ahead of the mass."""
    return float(s[0] + model.rest_length * math.cos(model.touchdown_angle))


def phase_energies(model: SlipModel, phases: list[Phase], samples: int = 50) -> np.ndarray:
    """Energy [J] at ``samples`` instants of each phase (with that phase's legs on the ground)."""
    out = []
    for ph in phases:
        for ti in np.linspace(ph.t0, ph.t1, samples):
            out.append(model.energy(ph.solution(ti), ph.feet))
    return np.array(out)
