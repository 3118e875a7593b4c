"""Event-driven simulation of the closed-loop hybrid system, Ames (19) / Zhao (3).

Each domain's flow is integrated by ``scipy.integrate.solve_ivp`` (DOP853) until its
guard crosses zero decreasing (a terminal event located on the dense output; a height guard's
point that dips below the ground and back within one integration step shows as a minimum of
its height below zero, and the strike is then located before it); then the
reset map of the edge (impact, relabelling) is applied and the next domain starts. A
height guard whose point starts on the ground (a foot lifting off, the trailing foot after
an impact) is armed once the point has risen ``Tolerances.clearance`` above it: armed at
once, whether it fires at the domain's first instant would depend on the sign of the
rounding of the point's height there. A step ends at the relabelling edge; tau restarts
there. The run stops with a :class:`SimulationError` where the motion leaves the
admissible set (Zhao (15)): a held contact pulling on the ground or slipping, a swing foot
striking behind the stance foot or going into the ground as it leaves it, a fall of the
hip, a guard never reached, and an impact that is not a valid model of the strike: one whose
impulse on a held contact pulls, or after which a contact it releases (the trailing foot of a
single-support gait) moves into the ground. The plastic impact (Ames (4), Zhao (18)) holds only
the contacts of the next domain; it describes the strike only if every other contact then
leaves the ground (the impact hypotheses of Grizzle, Abba and Plestan 2001 and Westervelt,
Grizzle and Koditschek 2003: at the strike the former stance leg lifts off without interaction
with the ground; the HZD book, Westervelt et al. 2007, checks it as the sign of that leg end's
vertical velocity after the impact). A released point moving into the ground would need an
impulse of its own: the strike is then a double support, which the model of the gait lacks.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from hzd_cli.errors import SimulationError
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints, normal_index
from hzd_cli.model.dynamics.impact import ImpactResult
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop

log = logging.getLogger(__name__)

#: Relative excess over mu a friction check tolerates (rounding of a cone met with equality).
FRICTION_TOLERANCE = 1e-6
#: Downward speed [m/s] of a contact point released by an impact that the lift-off check tolerates:
#: above the rounding of a velocity computed from a state on the guard, well below the lift speed a
#: design asks (phzd_problem's trailing-foot row: 1e-3 m/s).
LIFT_OFF_TOLERANCE = 1e-6
#: Evaluations of the closed loop's dynamics one domain's integration may take: far above what a
#: shipped gait's domain needs (docs/performance.md), so that a design whose loop is too stiff to
#: integrate is refused in about a minute instead of running for hours.
MAX_EVALUATIONS = 50_000


@dataclass(frozen=True)
class Tolerances:
    """Integration settings: relative and absolute tolerance, longest domain time [s], and the
    clearance [m]: a height guard whose point starts lower is armed once the point has risen
    that high, and sinking that deep first is recorded (:meth:`Simulator.flow`); well above
    the rounding of a held point's height, well below a swing foot's rise."""

    rtol: float = 1e-10
    atol: float = 1e-10
    max_domain_time: float = 3.0
    clearance: float = 1e-6


@dataclass
class Segment:
    """The flow in one domain.

    Attributes:
        step: Step index (a step ends at a relabelling reset).
        domain: Domain index.
        t: Sample times (N,) [s].
        x: States (N, 2 nv) at the samples; the last one lies on the guard.
        tau_start: y_sa at the beginning of the step.
        impact: Impact at the reset leaving the domain (None if smooth).
        x_plus: State after that reset.
        lift_off: Per contact that impact releases (held in the domain, not after it): the vertical
            velocity of its point just after the impact [m/s] (> 0: it lifts off, as the impact model
            assumes; the trailing foot of a single-support gait).
        relabels: Whether that reset ends the step (relabelling).
        below_ground: Time [s] where the guard's point sank ``Tolerances.clearance`` below the
            ground before its guard was armed (it left the ground downwards), else None.
        min_normal_force: Smallest normal force of a held contact over the samples [N].
        max_friction_ratio: Largest |F_x| / F_z of a held contact over the samples.
        samples: Per-sample records (when checked): ``u`` (N, m) [N m], ``wrench`` (N, k) [N],
            ``tau`` (N,) [s], ``y1`` (N,), ``y2`` and ``dy2`` (N, p), ``actual`` (N, p).
    """

    step: int
    domain: int
    t: np.ndarray
    x: np.ndarray
    tau_start: float
    impact: ImpactResult | None = None
    x_plus: np.ndarray | None = None
    relabels: bool = False
    lift_off: dict[str, float] = field(default_factory=dict)
    below_ground: float | None = None
    min_normal_force: float = np.inf
    max_friction_ratio: float = 0.0
    samples: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class Trajectory:
    """A simulated run: its segments, and the contact violations recorded with pinned contacts."""

    segments: list[Segment] = field(default_factory=list)
    violations: list[SimulationError] = field(default_factory=list)

    @property
    def step_ends(self) -> list[np.ndarray]:
        """State on the last domain's guard at the end of every step (before the reset)."""
        return [s.x[-1] for s in self.segments if s.relabels]

    def step_times(self) -> list[float]:
        ends = [s.t[-1] for s in self.segments if s.relabels]
        starts = [self.segments[0].t[0]] + ends[:-1]
        return [e - s for s, e in zip(starts, ends)]


class Simulator:
    """Simulates a :class:`ClosedLoop` step after step.

    Args:
        loop: The closed-loop system.
        tolerances: Integration settings.
        samples_per_second: Density of the recorded samples.
        enforce_friction: Stop where a contact leaves its friction cone (Zhao (15)); otherwise
            the largest |F_x|/F_z is only recorded (Ames 2011 models no friction limit).
        unilateral: Stop where a held contact pulls on the ground (normal force or impulse < 0);
            otherwise treat contacts as pins, as the pinned model (1) of Ames 2011 does, and
            record each such event in ``Trajectory.violations``.
    """

    def __init__(self, loop: ClosedLoop, tolerances: Tolerances = Tolerances(), samples_per_second: float = 500.0,
                 enforce_friction: bool = False, unilateral: bool = True):
        self.loop = loop
        self.tol = tolerances
        self.rate = samples_per_second
        self.enforce_friction = enforce_friction
        self.unilateral = unilateral
        self._violations: list[SimulationError] = []

    def flow(self, i: int, x0: np.ndarray, t0: float, tau_start: float, step: int, record: bool = True,
             fractions: np.ndarray | None = None) -> Segment:
        """Integrate domain i from x0 until its guard; returns the segment (last state on the guard),
        sampled at ``samples_per_second`` or, with ``fractions`` (from 0 to 1), at those fractions
        of the domain's duration (samples that move continuously with the state).

        A height guard whose point starts less than ``Tolerances.clearance`` above the ground is
        armed once the point has risen to that clearance (the flow is integrated to that event
        first, then on to the guard): the height of a point on the ground at rest (a foot at
        lift-off) has the sign of its rounding, and a guard armed at once would end a foot that
        sinks before it rises at the first instant or not by that sign alone. Sinking
        ``clearance`` below the ground before the guard is armed is recorded in
        ``Segment.below_ground`` (a checked run stops there)."""
        loop = self.loop
        n = loop.n
        kin0 = RobotKinematics(loop.robot, x0[:n], x0[n:])
        _, _, anchor, _ = contact_constraints(kin0, loop.system.domains[i].contacts)
        domain = loop.system.domains[i]

        def rhs(t: float, x: np.ndarray) -> np.ndarray:
            try:
                return loop.evaluate(i, x, tau_start, anchor).xdot
            except (ZeroDivisionError, FloatingPointError, np.linalg.LinAlgError) as error:
                raise SimulationError(f"the state left the region where the outputs and dynamics are defined "
                                      f"({error})", step=step, time=float(t), domain=domain.name,
                                      reason="undefined") from error

        def guard(_t: float, x: np.ndarray) -> float:
            return loop.guard(i, x, tau_start, anchor)

        guard.terminal, guard.direction = True, -1.0
        t_max, clearance = t0 + self.tol.max_domain_time, self.tol.clearance
        pieces, start, x_start, below = [], t0, x0, None
        if domain.spec.guard[0] == "height" and loop.guard(i, x0, tau_start, anchor) < clearance:
            def risen(_t: float, x: np.ndarray) -> float:
                return loop.guard(i, x, tau_start, anchor) - clearance

            def sunk(_t: float, x: np.ndarray) -> float:
                return loop.guard(i, x, tau_start, anchor) + clearance

            risen.terminal, risen.direction = True, 1.0
            sunk.terminal, sunk.direction = False, -1.0
            sol = self._integrate(rhs, start, t_max, x_start, [risen, sunk], record, step, domain.name)
            if sol.status != 1:
                raise SimulationError(f"'{domain.spec.guard[1]}' did not rise {clearance:g} m above the ground, where "
                                      f"its guard is armed, within {self.tol.max_domain_time} s", step=step,
                                      time=float(sol.t[-1]), domain=domain.name, reason="guard_not_reached",
                                      hint="the foot does not leave the ground; check the lift-off state")
            below = float(sol.t_events[1][0]) if len(sol.t_events[1]) else None
            start, x_start = float(sol.t_events[0][0]), sol.y_events[0][0]
            pieces.append(sol)
        lowest = self._height_minimum(i)
        sol = self._integrate(rhs, start, t_max, x_start, [guard] + lowest, record, step, domain.name,
                              closest=(lambda s: closest_approach(guard, s, domain.spec.guard[1])) if lowest else None)
        dips = [t for t, y in zip(sol.t_events[1], sol.y_events[1]) if guard(t, y) < 0.0] if lowest else []
        if dips:
            sol = self._crossing_before(rhs, start, x_start, float(dips[0]), guard, step, domain.name) or sol
        if sol.status != 1 or len(sol.t_events[0]) == 0:
            raise SimulationError(f"the guard ({domain.spec.guard[0]} of {domain.spec.guard[1]}) was not reached "
                                  f"within {self.tol.max_domain_time} s", step=step, time=float(sol.t[-1]),
                                  domain=domain.name, reason="guard_not_reached",
                                  hint="the gait is not periodic from this state; check the fixed point and eps")
        pieces.append(sol)
        t_end = float(sol.t_events[0][0])
        x_end = sol.y_events[0][0]
        if record:
            count = max(2, int(np.ceil((t_end - t0) * self.rate)) + 1)
            ts = t0 + (t_end - t0) * np.asarray(fractions) if fractions is not None else np.linspace(t0, t_end, count)
            xs = pieces[-1].sol(ts).T
            if len(pieces) > 1:
                early = ts < start
                xs[early] = pieces[0].sol(ts[early]).T
            xs[-1] = x_end
        else:
            ts, xs = np.array([t0, t_end]), np.stack([x0, x_end])
        return Segment(step, i, ts, xs, tau_start, below_ground=below)

    def _height_minimum(self, i: int) -> list:
        """[event] at the minima of a height guard's point's height (its rate crossing zero upward,
        not terminal), or [] for a force guard. Between two integration steps the point may go below the
        ground and back: the guard's sign is the same at both, so only the minimum shows the strike."""
        loop, domain = self.loop, self.loop.system.domains[i]
        if domain.spec.guard[0] != "height":
            return []
        point, n = domain.spec.guard[1], loop.n

        def lowest(_t: float, x: np.ndarray) -> float:
            return RobotKinematics(loop.robot, x[:n], x[n:]).point(point)[1].rate

        lowest.terminal, lowest.direction = False, 1.0
        return [lowest]

    def _crossing_before(self, rhs, t0: float, x0: np.ndarray, t_dip: float, guard, step: int, domain: str):
        """The flow from (t0, x0) integrated again to t_dip (a minimum of the guard below zero) with dense output,
        and its first downward crossing of the guard located on it by Brent's method: a solution whose
        only event is that crossing (status 1), as the guard's own event would have given. None where
        the new integration ends at t_dip above the ground (a minimum that was below it by rounding only)."""
        sol = self._integrate(rhs, t0, t_dip, x0, [], True, step, domain)
        heights = np.array([guard(t, y) for t, y in zip(sol.t, sol.y.T)])
        if not heights[-1] < 0.0 or not np.any(heights > 0.0):
            return None
        k = int(np.flatnonzero(heights > 0.0)[-1])
        t_cross = brentq(lambda t: guard(t, sol.sol(t)), float(sol.t[k]), t_dip, xtol=1e-14)
        sol.t_events, sol.y_events, sol.status = [np.array([t_cross])], [sol.sol(t_cross)[None, :]], 1
        return sol

    def _integrate(self, rhs, t0: float, t1: float, x0: np.ndarray, events: list, dense: bool, step: int,
                   domain: str, closest: Callable[[Any], str] | None = None):
        """solve_ivp (DOP853) of the flow from (t0, x0) to t1 or a terminal event; an integration
        failure, or one that needs more than MAX_EVALUATIONS of the dynamics, is a SimulationError (with
        ``closest``'s account of the integrated part where one is given)."""
        evaluations = [0]

        def counted(t: float, x: np.ndarray) -> np.ndarray:
            evaluations[0] += 1
            if evaluations[0] > MAX_EVALUATIONS:
                raise SimulationError(f"integration stopped after {MAX_EVALUATIONS} evaluations of the dynamics: "
                                      f"the closed loop is too stiff or too fast here", step=step, time=float(t),
                                      domain=domain, reason="integration",
                                      hint="check the gait's walking functions and eps")
            return rhs(t, x)

        sol = solve_ivp(counted, (t0, t1), x0, method="DOP853", rtol=self.tol.rtol, atol=self.tol.atol, events=events,
                        dense_output=dense)
        if sol.status == -1:
            account = closest(sol) if closest is not None else ""
            raise SimulationError(f"integration failed ({sol.message}){account}", step=step, time=float(sol.t[-1]),
                                  domain=domain, reason="integration",
                                  hint="the swing foot grazes the ground: the gait needs more clearance, or the "
                                       "state is far from its orbit" if account else "")
        return sol

    def run(self, x: np.ndarray, steps: int, *, domain: int | None = None, start_with_reset: bool = True,
            record: bool = True, check: bool = True, tau_start: float | None = None) -> Trajectory:
        """Simulate ``steps`` steps.

        Args:
            x: Initial state (2 nv,): on the guard of the last domain when ``start_with_reset``
                (a fixed point of Ames Sect. 2), otherwise at the start of ``domain``.
            steps: Number of steps (relabelling resets) to simulate.
            domain: Starting domain (default: the first after the last domain's reset).
            start_with_reset: Apply the reset of the last domain first.
            record: Keep samples for figures (else only the segment end points).
            check: Check admissibility along the way (raises SimulationError).
            tau_start: The first step's tau offset (Ames (15)) where ``x`` is not where that step began
                (a state within it); by default the closed loop's at ``x``.
        """
        system = self.loop.system
        last = len(system) - 1
        trajectory = Trajectory()
        self._violations = trajectory.violations
        i = 0 if domain is None else domain
        t = 0.0
        if start_with_reset:
            x, impact, _ = self._reset(last, x, 0, check, 0.0)
        tau_start = self.loop.tau_start(x) if tau_start is None else tau_start
        step = 0
        while step < steps:
            seg = self.flow(i, x, t, tau_start, step, record)
            if check:
                self._check_segment(seg)
            x_plus, impact, seg.lift_off = self._reset(i, seg.x[-1], step, check, float(seg.t[-1]))
            seg.impact, seg.x_plus = impact, x_plus
            seg.relabels = system.domains[i].spec.relabel
            trajectory.segments.append(seg)
            t, x = float(seg.t[-1]), x_plus
            if system.domains[i].spec.relabel:
                step += 1
                tau_start = self.loop.tau_start(x)
                if record and steps > 2:
                    log.info(f"simulate: step {step}/{steps} done at t = {t:.3f} s")
            i = system.next_index(i)
        return trajectory

    def _reset(self, i: int, x: np.ndarray, step: int, check: bool,
               time: float) -> tuple[np.ndarray, ImpactResult | None, dict[str, float]]:
        """The reset leaving domain i at x: the state after it, the impact, and the lift-off speed of
        each contact the impact releases; checked (``check``) against a pulling impulse and a released
        contact moving into the ground."""
        n = self.loop.n
        q, v, impact = self.loop.system.reset(i, x[:n], x[n:])
        lift_off = {} if impact is None else self.lift_off_speeds(i, x[:n], impact)
        if check and impact is not None:
            domain = self.loop.system.domains[i].name
            for role in impact.rows:
                if impact.compressive_margin(role) < 0:
                    self._violation(SimulationError(f"the impact on '{role}' pulls on the ground (normal impulse "
                                                    f"{impact.normal_impulse(role):.3g} N s)", step=step, time=time,
                                                    domain=domain, reason="impulse"))
            for role, speed in lift_off.items():
                if speed < -LIFT_OFF_TOLERANCE:
                    self._violation(SimulationError(
                        f"'{role}' moves into the ground at {speed:.3g} m/s after the impact on "
                        f"{', '.join(repr(r) for r in impact.rows)}: the impact model, which releases it, is not "
                        "valid here (a released contact must lift off)", step=step, time=time, domain=domain,
                        reason="lift_off", hint="the strike is a double support the gait's model does not have; "
                                                "design the gait with the trailing foot lifting off after the impact"))
        return np.concatenate([q, v]), impact, lift_off

    def lift_off_speeds(self, i: int, q: np.ndarray, impact: ImpactResult) -> dict[str, float]:
        """Vertical velocity [m/s] just after ``impact`` (the reset leaving domain i, configuration q
        before relabelling) of each contact point domain i holds and the impact does not."""
        robot = self.loop.robot
        released = [c for c in self.loop.system.domains[i].contacts if c not in impact.rows]
        if not released:
            return {}
        kin = RobotKinematics(robot, q, impact.v_plus)
        return {c: float(kin.point(robot.description.contacts[c].point)[1].rate) for c in released}

    def _check_segment(self, seg: Segment) -> None:
        """Record inputs, forces and outputs at the samples and check admissibility (Zhao (15))."""
        loop = self.loop
        domain = loop.system.domains[seg.domain]
        guard_contact = domain.spec.guard[1] if domain.spec.guard[0] == "normal_force" else None
        rec: dict[str, list] = {k: [] for k in ("u", "wrench", "tau", "y1", "y2", "dy2", "actual")}
        for k, (t, x) in enumerate(zip(seg.t, seg.x)):
            ev = loop.evaluate(seg.domain, x, seg.tau_start, None, check=True)
            out = ev.outputs
            for key, value in (("u", ev.u), ("wrench", ev.wrench), ("tau", out.tau.value), ("y1", out.y1),
                               ("y2", [y.value for y in out.y2]), ("dy2", [y.rate for y in out.y2]),
                               ("actual", [y.value for y in out.actual])):
                rec[key].append(value)
            if k < len(seg.t) - 1:
                self._check_contacts(seg, ev, domain, guard_contact, float(t))
        seg.samples = {k: np.asarray(v, dtype=float) for k, v in rec.items()}
        self._check_strike(seg, domain)

    def _check_contacts(self, seg: Segment, ev, domain, guard_contact: str | None, t: float) -> None:
        """Normal forces compressive (but the guard contact's, which reaches zero at the guard) and
        each foot's friction cone, |F_x| <= mu times the normal forces of the foot's contacts."""
        robot, desc = self.loop.robot, self.loop.robot.description
        normal = {role: float(ev.wrench[ev.dynamics.contact_rows[role]][normal_index(robot, role)])
                  for role in domain.contacts}
        for role in domain.contacts:
            fz = normal[role]
            if role != guard_contact:
                if fz < 0:
                    self._violation(SimulationError(f"contact '{role}' pulls on the ground (normal force {fz:.3g} N)",
                                                    step=seg.step, time=t, domain=domain.name, reason="normal_force"))
                seg.min_normal_force = min(seg.min_normal_force, fz)
            if desc.contacts[role].type == "vertical":
                continue
            fx = float(ev.wrench[ev.dynamics.contact_rows[role]][0])
            foot = sum(f for other, f in normal.items() if desc.foot_of(other) == desc.foot_of(role))
            ratio = abs(fx) / foot if foot > 0 else np.inf
            seg.max_friction_ratio = max(seg.max_friction_ratio, float(ratio))
            mu = desc.contacts[role].friction
            if self.enforce_friction and ratio > mu * (1.0 + FRICTION_TOLERANCE):
                raise SimulationError(f"contact '{role}' slips: |F_x| = {abs(fx):.3g} N > mu F_z = {mu * foot:.3g} N "
                                      f"(mu = {mu}, the foot's normal force)", step=seg.step, time=t,
                                      domain=domain.name, reason="friction")

    def _violation(self, error: SimulationError) -> None:
        """Raise a contact violation, or record it where contacts are pins."""
        if self.unilateral:
            raise error
        self._violations.append(error)

    def _check_strike(self, seg: Segment, domain) -> None:
        """A heel or foot strike must land ahead of the stance contacts (else it is a scuff), and its
        point must leave the ground upwards (else it went into the ground)."""
        if domain.spec.guard[0] != "height":
            return
        if seg.below_ground is not None:
            raise SimulationError(f"'{domain.spec.guard[1]}' went more than {self.tol.clearance:g} m into the ground "
                                  "as it left it", step=seg.step, time=seg.below_ground, domain=domain.name,
                                  reason="foot_below_ground",
                                  hint="the foot is driven into the ground at lift-off (e.g. a contact force released "
                                       "there makes the inputs jump)")
        if not domain.spec.impact:
            return
        loop, desc = self.loop, self.loop.robot.description
        kin = RobotKinematics(loop.robot, seg.x[-1][:loop.n], seg.x[-1][loop.n:])
        strike = kin.point(domain.spec.guard[1])[0].value
        stance = [kin.point(desc.contacts[c].point)[0].value for c in domain.contacts]
        if strike <= max(stance) + 1e-6:
            raise SimulationError(f"'{domain.spec.guard[1]}' struck the ground behind the stance contact "
                                  "(scuffing)", step=seg.step, time=float(seg.t[-1]), domain=domain.name,
                                  reason="scuff", hint="the swing foot does not clear the ground")


def closest_approach(guard: Callable[[float, np.ndarray], float], sol: Any, point: str) -> str:
    """Where a height guard's point came lowest above the ground along an integration's steps without
    crossing it (a strike the flow grazed and missed, after which the step runs past its phase), as a
    clause of the error; empty where it went below or the integration has no step."""
    heights = np.array([guard(t, y) for t, y in zip(sol.t, sol.y.T)])
    falling = np.flatnonzero(np.diff(heights) < 0.0)
    if falling.size == 0 or not np.all(heights > 0.0):
        return ""
    k = int(falling[0] + np.argmin(heights[falling[0]:]))
    return (f"; '{point}' came lowest {1e3 * heights[k]:.3g} mm above the ground at t = {sol.t[k]:.4f} s "
            "without striking it")
