"""A designed gait checked by the product's own simulator and Poincare map before it is kept.

The designed step must be the simulated step: from the design's state on the last guard the
closed loop (with the design's eps) is simulated with every admissibility check (Zhao (15),
friction cones enforced where the design imposed them) and compared with the transcription
at every domain's end; then Newton's fixed point of the Poincare map and its eigenvalues
(Zhao (44)-(50)) decide stability. A gait whose problem integrates the closed loop (the SLIP-inspired
one) has no designed step to compare with: :func:`check_orbit` checks its return to x^- instead.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hzd_cli.errors import HzdError, SimulationError
from hzd_cli.model.optimization.gait_design import GaitDesign
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.stability.poincare import StabilityResult, section_point, stability

#: Integration of the checks [rtol, atol].
CHECK_TOLERANCES = Tolerances(rtol=1e-10, atol=1e-10, max_domain_time=3.0)
#: Integration of the one-step check of :func:`periodic_step`: its bound STEP_TOLERANCE is
#: five orders above what 1e-8 leaves.
STEP_CHECK_TOLERANCES = Tolerances(rtol=1e-8, atol=1e-8, max_domain_time=3.0)
#: Integration of the Poincare map's steps: the check decides stability, not the eigenvalues' last
#: digits, and 1e-8 keeps them to four (docs/collocation.md) at a lower price than 1e-10.
MAP_TOLERANCES = Tolerances(rtol=1e-8, atol=1e-8, max_domain_time=3.0)
#: Largest difference between a designed and a simulated domain end (state [rad, m, rad/s, m/s]) for
#: the design to count as the closed loop's own step.
STEP_TOLERANCE = 5e-3
#: Steps a check simulates admissibly before the Poincare map is linearized.
CHECK_STEPS = 3
#: ``stability_error`` of a design the simulation refused: its map is not linearized.
NOT_COMPUTED = "not computed: the design failed the simulation"


@dataclass
class DesignCheck:
    """What the simulator and the Poincare map say about a design.

    Attributes:
        state_difference: Largest |simulated - designed| state at the domains' ends of the first step
            (all coordinates but the base's x, which the step translates).
        time_difference: Largest |simulated - designed| domain duration [s].
        simulated_steps: Steps simulated admissibly.
        failure: Why the simulation stopped, or None.
        stability: The Poincare map's fixed point and eigenvalues, or None (not reached).
        stability_error: Why the fixed point was not found, or None.
        compared_with: What the simulated step's ends were compared with, for :meth:`reason`.
    """

    state_difference: float
    time_difference: float
    simulated_steps: int
    failure: SimulationError | None
    stability: StabilityResult | None
    stability_error: str | None
    compared_with: str = "the designed one at a domain's end"

    @property
    def max_eigenvalue(self) -> float:
        return float(np.max(self.stability.magnitudes)) if self.stability is not None else float("nan")

    @property
    def simulated(self) -> bool:
        """The simulation's part of the check passed: admissible steps that are the designed one."""
        return self.failure is None and self.state_difference <= STEP_TOLERANCE

    @property
    def linearized(self) -> bool:
        """The Poincare map was linearized, or found to have no fixed point."""
        return self.stability is not None or (self.stability_error is not None and self.simulated)

    @property
    def passed(self) -> bool:
        return self.simulated and self.stability is not None and self.stability.stable

    def reason(self) -> str:
        """Why the design fails the check (empty if it passes)."""
        if self.failure is not None:
            return f"the simulated gait is not admissible: {self.failure}"
        if self.state_difference > STEP_TOLERANCE:
            return (f"the simulated step differs from {self.compared_with} by {self.state_difference:.3g} "
                    f"(more than {STEP_TOLERANCE:g})")
        if self.stability is None:
            return f"no fixed point of the Poincare map: {self.stability_error}"
        if not self.stability.stable:
            return f"the gait is unstable: largest Poincare eigenvalue magnitude {self.max_eigenvalue:.4f}"
        return ""


def periodic_step(loop: ClosedLoop, x_minus: np.ndarray) -> tuple[float, float]:
    """One step of the closed loop from x^- (2 nv,) with every admissibility check: the largest
    |x_end - x^-| over every coordinate but the base's x [rad, m, rad/s, m/s], and the step's duration
    [s]. A gait whose orbit is one step (Ames Theorem 1) returns to x^-; raises SimulationError where the
    step is not admissible (checked at the recorded samples, 500 per second: a run without them checks
    the domains' starts only)."""
    run = Simulator(loop, STEP_CHECK_TOLERANCES).run(x_minus, 1, record=True, check=True)
    return state_difference(loop, run.step_ends[0], x_minus), run.step_times()[0]


def state_difference(loop: ClosedLoop, a: np.ndarray, b: np.ndarray) -> float:
    """Largest |a - b| of two states (2 nv,) over every coordinate but the base's x, which a step
    translates [rad, m, rad/s, m/s]."""
    keep = np.arange(2 * loop.n) != loop.robot.coordinate_index("base_x")
    return float(np.max(np.abs((a - b)[keep])))


def check_design(loop: ClosedLoop, design: GaitDesign, steps: int = CHECK_STEPS,
                 friction: bool = True) -> DesignCheck:
    """Simulate ``steps`` steps from the design's x^- and, if they pass, compute its Poincare stability."""
    check = simulate_design(loop, design, steps, friction)
    return with_stability(loop, design.x_minus, check, friction) if check.simulated else check


def simulate_design(loop: ClosedLoop, design: GaitDesign, steps: int = CHECK_STEPS,
                    friction: bool = True) -> DesignCheck:
    """The check's simulation alone: ``steps`` admissible steps from the design's x^- and the first one
    against the design; ``stability`` and ``stability_error`` stay None where it passes (see
    :func:`with_stability`), since the map's linearization is the check's costly part."""
    sim = Simulator(loop, CHECK_TOLERANCES, enforce_friction=friction)
    try:
        first = sim.run(design.x_minus, 1, record=True, check=True)
    except SimulationError as error:
        return DesignCheck(np.inf, np.inf, 0, error, None, NOT_COMPUTED)
    ends = [seg.x[-1] for seg in first.segments]
    designed = [d.x[-1] for d in design.steps]
    state = max(state_difference(loop, e, d) for e, d in zip(ends, designed))
    durations = [float(seg.t[-1] - seg.t[0]) for seg in first.segments]
    time = max(abs(a - d.duration) for a, d in zip(durations, design.steps))
    failure, walked = None, 1
    try:
        sim.run(design.x_minus, steps, record=True, check=True)
        walked = steps
    except SimulationError as error:
        failure, walked = error, error.step
    check = DesignCheck(state, time, walked, failure, None, None)
    return check if check.simulated else replace(check, stability_error=NOT_COMPUTED)


def with_stability(loop: ClosedLoop, x_minus: np.ndarray, check: DesignCheck, friction: bool = True) -> DesignCheck:
    """``check`` (of :func:`simulate_design` or :func:`check_orbit`) with the Poincare map's fixed point and
    eigenvalues (Zhao (44)-(50)) from the gait's x^- (2 nv,), or why no fixed point was found."""
    result, message = None, None
    try:
        last, step = loop.system.domains[-1], Simulator(loop, MAP_TOLERANCES, enforce_friction=friction)
        result = stability(lambda x: step.run(x, 1, record=False, check=False).step_ends[0], loop.robot,
                           last.contacts, section_point(last), x_minus)
    except HzdError as error:
        message = str(error)
    return replace(check, stability=result, stability_error=message)


def check_orbit(loop: ClosedLoop, x_minus: np.ndarray, steps: int = CHECK_STEPS, friction: bool = True) -> DesignCheck:
    """The check of a gait whose problem integrates the closed loop itself (Zhao (63)): ``steps`` admissible
    steps from x^- (2 nv,), the first one back at x^- (``state_difference``: the orbit's periodicity, with
    the check's tolerances; ``time_difference`` 0, the step being the problem's own), then the Poincare
    map's stability at the loop's eps, on which such a problem has no row."""
    try:
        run = Simulator(loop, CHECK_TOLERANCES, enforce_friction=friction).run(x_minus, steps, record=True,
                                                                              check=True)
    except SimulationError as error:
        return DesignCheck(np.inf, np.inf, error.step, error, None, NOT_COMPUTED)
    check = DesignCheck(state_difference(loop, run.step_ends[0], x_minus), 0.0, steps, None, None, None,
                        compared_with="x^- at the step's end (the orbit is not periodic)")
    if not check.simulated:
        return replace(check, stability_error=NOT_COMPUTED)
    return with_stability(loop, x_minus, check, friction)
