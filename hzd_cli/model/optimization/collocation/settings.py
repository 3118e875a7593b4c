"""The user constants of a transcribed gait problem (Zhao Appendix A and B)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hzd_cli.model.optimization.collocation import hermite_simpson as hs

#: Intervals per domain when a robot or the user does not say (Hermite-Simpson: 2 K + 1 points).
DEFAULT_INTERVALS = 8
#: The margin a back-off widens, per row family a simulated design broke (SimulationError.reason),
#: and its value there: the rows hold at the mesh's points, the simulation checks between them too
#: (docs/collocation.md, "Backing off a broken margin").
BACK_OFF = {"friction": ("friction_margin", 0.03), "normal_force": ("force_margin", 0.02),
            "impulse": ("impulse_tolerance", 5e-4), "lift_off": ("lift_speed", 0.04)}


@dataclass(frozen=True)
class TranscriptionSettings:
    """Constants of the gait problem.

    Attributes:
        epsilon: Controller gain eps [1/s] of the closed loop the problem designs (Zhao (32), (34)).
        y1_gain: k1 of the relative degree one row [1/s]; None: 2 eps (Ames (17)).
        intervals: Hermite-Simpson intervals per domain (empty: DEFAULT_INTERVALS each).
        sigma: Bound on the output rates after a minor impact, Zhao (RC6) [rad/s].
        h_max: Peak of the swing-foot clearance quadratic h_quad, Zhao (RC9-10) [m].
        min_step_length: MIN_steplength of Zhao (RC11) [m].
        max_step_time: Upper bound on tau at the end of the step [s].
        torque_scale: Fraction of the actuators' bounds the gait may use (RC8); None: no bound
            (Ames 2011's kneed biped has none).
        force_margin: Smallest normal force of a held contact, as a fraction of the robot's weight.
        impulse_tolerance: Tensile normal impulse a held contact may take at an impact, relative to
            the striking contact's (the boundary between held and released).
        min_duration, max_duration: Bounds on each domain's duration [s].
        transversality: Smallest downward speed of a height guard's point at its strike [m/s].
        strike_speed: Largest downward speed of a height guard's point at its strike [m/s], the
            guard's rate bounded from the other side (a gentler foot strike, against a compliant
            contact's rebound: docs/validation.md); above ``transversality``; None: no bound.
        max_eigenvalue: Largest eigenvalue delta^2 of the restricted Poincare map of a gait with one
            domain, one point contact and one degree of under-actuation (Ames 2011 Sect. 6; Westervelt
            et al. 2003: zeta- -> delta^2 zeta- + W, delta = L+ / L- the angular momenta about the
            stance contact after and before the impact), in (0, 1); None: no bound.
        lift_speed: Smallest upward speed [m/s] just after an impact of each contact the impact
            releases (the trailing foot of a single-support gait): the impact model holds only the
            next domain's contacts and is valid only if the others lift off; a margin, since at
            0.001 m/s (the kneed biped's Theorem 1 gait) the states of a neighbouring orbit already
            drive the foot into the ground (docs/validation.md).
        friction: Impose the friction cones (Zhao (15)); Ames 2011's pinned point feet have none.
        friction_margin: Fraction of each contact's friction coefficient the design leaves unused
            (the cones are |F_x| <= (1 - margin) mu F_z).
        first_interval: In domains that an impact starts, the first interval's length relative to
            the domain's others (the outputs' transients right after an impact are fastest).
        last_interval: In domains that end in an impact, the last interval's length relative to
            the others (the swing leg brakes fastest just before it strikes).
        max_rate: Largest |rate| of a damped walking function, a2, a4 and a6 [rad/s, 1/s]
            (walking_rates.py): about twice the fastest of the shipped subjects' ECWF fits (28.4);
            None: no bound.
    """

    epsilon: float = 20.0
    y1_gain: float | None = None
    intervals: tuple[int, ...] = ()
    sigma: float = 0.1
    h_max: float = 0.01
    min_step_length: float = 0.0
    max_step_time: float = 2.0
    torque_scale: float | None = 1.0
    force_margin: float = 0.005
    impulse_tolerance: float = 1e-3
    min_duration: float = 0.005
    max_duration: float = 2.0
    transversality: float = 0.01
    strike_speed: float | None = None
    max_eigenvalue: float | None = None
    lift_speed: float = 0.02
    friction: bool = True
    friction_margin: float = 0.0
    first_interval: float = 0.25
    last_interval: float = 0.25
    scale_by_start: bool = False
    max_rate: float | None = 60.0

    @property
    def k1(self) -> float:
        return 2.0 * self.epsilon if self.y1_gain is None else float(self.y1_gain)

    def backed_off(self, reason: str | None) -> TranscriptionSettings | None:
        """These settings with the margin of the row family a simulation broke widened to BACK_OFF's
        value; None where the reason has no margin or it is that wide already."""
        if reason not in BACK_OFF:
            return None
        name, value = BACK_OFF[reason]
        current = getattr(self, name)
        wider = min(current, value) if name == "impulse_tolerance" else max(current, value)
        return None if wider == current else replace(self, **{name: wider})

    def fractions_of(self, system) -> list[np.ndarray]:
        """Each domain's interval fractions (K,): graded where an impact enters or ends the domain."""
        n, d = len(system), system.domains
        return [hs.interval_fractions(K, self.first_interval if d[(i - 1) % n].spec.impact else 1.0,
                                      self.last_interval if d[i].spec.impact else 1.0)
                for i, K in enumerate(self.intervals_of(n))]

    def intervals_of(self, domains: int) -> list[int]:
        if not self.intervals:
            return [DEFAULT_INTERVALS] * domains
        if len(self.intervals) != domains:
            raise ValueError(f"{len(self.intervals)} interval counts for {domains} domains")
        return list(self.intervals)
