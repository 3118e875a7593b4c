"""Bipedal spring-mass (SLIP) walking: Zhao Sect. II-B eq. (1), Fig. 5; Geyer et al. 2006.

The model (Geyer, Seyfarth and Blickhan 2006, "Compliant leg behaviour explains basic
dynamics of walking and running", Zhao's ref. 29): a point mass m on two massless linear
spring legs of rest length r0 and stiffness k. Zhao (1):

    p_com'' = (F_R(p_com) + F_L(p_com)) / m - g e_z,    F = k (r0 - l) (p_com - p_foot) / l,

with l = |p_com - p_foot| for a leg on the ground and F = 0 for a leg in the air. Two
domains (Zhao's order, Ex. 4/8): ``double_support`` (post-impact) and ``single_support``
(pre-impact). Transitions:

* touch-down: in single support, the swing leg lands when the mass descends through the
  height r0 sin(alpha_TD), at the fixed touch-down angle alpha_TD to the ground ahead of
  the mass; the new foot is at x + r0 cos(alpha_TD). The leg lands unloaded (length r0),
  so there is no impact and no loss: energy is conserved along the whole gait;
* lift-off: in double support, the trailing leg leaves the ground when its length returns
  to r0 (its spring force falls to zero).

State s = (x, z, x', z') [m, m, m/s, m/s] of the mass in the ground frame; feet are points
on the ground (z = 0) given by their x [m].

Return map (Geyer 2006): the Poincare section is the vertical leg orientation (VLO) in
single support, x = x_foot. At a given energy E a state on it is u = (z, z') [m, m/s]
(x' > 0 follows from E), so the map P: u -> u' is two-dimensional. Geyer's
one-dimensional apex map y -> y' (apex height at VLO, z' = 0) is its restriction to z' = 0, with slope dP_z/dz = J[0, 0];
it does not decide stability by itself, because off the fixed point z' != 0 at the next
VLO (e.g. m = 80 kg, k = 20 kN/m, r0 = 1 m, alpha = 69 deg, E = 820 J: |J[0, 0]| = 0.76
but the eigenvalues of J have |lambda| = 1.16, and a perturbed walk diverges). Here a gait
is stable iff both eigenvalues of the 2 x 2 Jacobian J = DP(u*) lie inside the unit circle.

Fixed points: the dynamics are reversible (x -> 2c - x, t -> -t) in each domain, and the
lift-off (trailing leg reaching r0) is the time reverse of the touch-down, so a walk whose
double support is symmetric about the mid-point c of the two feet (z' = 0 there) and whose
VLO has z' = 0 is periodic: the symmetric gaits of Geyer. They are the roots y* of the
mid-double-support vertical velocity as a function of the VLO height y (z' = 0), found by
scanning y and brentq; Newton's chord method on the full 2-D map then polishes u* and gives
the residual |P(u*) - u*|.

Jacobian by central differences with step h: the truncation error of the eigenvalues is
~6e-6 (h / 1e-4)^2 (measured at the stable gaits of the tests: they change by 6e-6 from
h = 1e-4 to 1e-6 and by 7e-8 from 1e-5 to 1e-6), while the integration noise of the map
(rtol = 1e-11, atol = 1e-12) is ~2e-15, i.e. ~2e-15 / h in the quotient; h = 1e-6 [m, m/s]
keeps both near 1e-9. A perturbed multi-step walk checks the result.

Events are located by ``solve_ivp`` (DOP853) on its dense output with a bracketing root
finder (|t - t_event| ~ 1e-15 s on the interpolant, whose error is ~ the tolerances).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, root

from hzd_cli.errors import InfeasibleError, SimulationError
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.stability.poincare import (
    central_difference_jacobian,
    newton_fixed_point,
)

#: Gravitational acceleration [m/s^2].
GRAVITY = 9.81
#: Central-difference step of the return-map Jacobian [m, m/s] (module docstring).
DEFAULT_STEP = 1e-6
#: Integrator settings (DOP853): rtol, atol, and the longest a domain may last [s] before it fails.
TOLERANCES = Tolerances(rtol=1e-11, atol=1e-12, max_domain_time=5.0)
SINGLE, DOUBLE = "single_support", "double_support"


@dataclass(frozen=True)
class SlipModel:
    """Parameters of the bipedal spring-mass model.

    Attributes:
        mass: m [kg].
        stiffness: k of each leg [N/m].
        rest_length: r0 [m].
        touchdown_angle: alpha_TD, the swing leg's angle to the ground at touch-down [rad].
        gravity: g [m/s^2].
    """

    mass: float
    stiffness: float
    rest_length: float
    touchdown_angle: float
    gravity: float = GRAVITY

    @property
    def touchdown_height(self) -> float:
        """Height of the mass at touch-down, r0 sin(alpha_TD) [m]."""
        return self.rest_length * math.sin(self.touchdown_angle)

    def leg_length(self, s: np.ndarray, foot: float) -> float:
        """|p_com - p_foot| [m] of a leg on the ground at x = foot."""
        return math.hypot(s[0] - foot, s[1])

    def leg_force(self, s: np.ndarray, foot: float) -> np.ndarray:
        """Spring force on the mass (2,) [N], k (r0 - l) (p - p_foot) / l (Zhao (1))."""
        return np.array(self._force(s, foot))

    def _force(self, s: np.ndarray, foot: float) -> tuple[float, float]:
        dx, dz = s[0] - foot, s[1]
        length = math.hypot(dx, dz)
        scale = self.stiffness * (self.rest_length - length) / length
        return scale * dx, scale * dz

    def rhs(self, t: float, s: np.ndarray, feet: tuple[float, ...]) -> list[float]:
        """s' (4,) for the legs on the ground at ``feet`` (Zhao (1))."""
        fx, fz = 0.0, 0.0
        for foot in feet:
            gx, gz = self._force(s, foot)
            fx, fz = fx + gx, fz + gz
        return [s[2], s[3], fx / self.mass, fz / self.mass - self.gravity]

    def energy(self, s: np.ndarray, feet: tuple[float, ...]) -> float:
        """Kinetic + gravitational + spring energy [J] with the legs at ``feet`` on the ground."""
        springs = sum(0.5 * self.stiffness * (self.rest_length - self.leg_length(s, f)) ** 2 for f in feet)
        return 0.5 * self.mass * (s[2] ** 2 + s[3] ** 2) + self.mass * self.gravity * s[1] + springs

    def apex_energy(self, height: float, speed: float) -> float:
        """Energy [J] of the mass at VLO (leg vertical, compressed to ``height``) moving at ``speed`` [m/s]."""
        return 0.5 * self.mass * speed ** 2 + self.mass * self.gravity * height + \
            0.5 * self.stiffness * (self.rest_length - height) ** 2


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


def section_state(model: SlipModel, u: np.ndarray, energy: float) -> np.ndarray:
    """Full state (4,) at VLO over the foot x = 0 from u = (z, z') and the energy [J].

    Raises:
        SimulationError: no single-support VLO state has that height and energy.
    """
    z, zdot = float(u[0]), float(u[1])
    if not model.touchdown_height < z < model.rest_length:
        raise SimulationError(f"VLO height {z:.6g} m outside (r0 sin alpha_TD, r0) = "
                              f"({model.touchdown_height:.6g}, {model.rest_length:.6g}) m", step=0, time=0.0,
                              domain=SINGLE, reason="section")
    kinetic = energy - model.apex_energy(z, 0.0) - 0.5 * model.mass * zdot ** 2
    if not kinetic > 0.0:
        raise SimulationError(f"energy {energy:.6g} J too low for a VLO at {z:.6g} m", step=0, time=0.0,
                              domain=SINGLE, reason="section")
    return np.array([0.0, z, math.sqrt(2.0 * kinetic / model.mass), zdot])


def touchdown_foot(model: SlipModel, s: np.ndarray) -> float:
    """x [m] of the swing foot landing at alpha_TD ahead of the mass."""
    return float(s[0] + model.rest_length * math.cos(model.touchdown_angle))


def step_from_vlo(model: SlipModel, s0: np.ndarray, tol: Tolerances) -> list[Phase]:
    """One step VLO -> touch-down -> lift-off -> next VLO; the stance foot is at x = s0[0].

    Returns:
        The three phases (single, double, single support).
    """
    first = single_support(model, float(s0[0]), s0, 0.0, tol, until="touchdown")
    foot = touchdown_foot(model, first.end)
    double = double_support(model, float(s0[0]), foot, first.end, first.t1, tol)
    last = single_support(model, foot, double.end, double.t1, tol, until="vlo")
    return [first, double, last]


def return_map(model: SlipModel, u: np.ndarray, energy: float, tol: Tolerances) -> np.ndarray:
    """P(u): the VLO state (z, z') [m, m/s] one step after the VLO state u at the given energy."""
    end = step_from_vlo(model, section_state(model, u, energy), tol)[-1].end
    return np.array([end[1], end[3]])


def midpoint_vertical_velocity(double: Phase) -> float:
    """z' [m/s] of a double support when the mass is midway between the feet (zero iff symmetric)."""
    c = 0.5 * (double.feet[0] + double.feet[1])
    if not double.start[0] < c < double.end[0]:
        raise SimulationError("the mass is not midway between the feet during the double support", step=0,
                              time=double.t1, domain=DOUBLE, reason="asymmetric")
    t = brentq(lambda t: double.solution(t)[0] - c, double.t0, double.t1, xtol=1e-15)
    return float(double.solution(t)[3])


def symmetry_residual(model: SlipModel, height: float, energy: float, tol: Tolerances) -> float:
    """Mid-double-support z' [m/s] after a VLO at ``height`` [m] with z' = 0 at ``energy`` [J]."""
    s0 = section_state(model, np.array([height, 0.0]), energy)
    first = single_support(model, 0.0, s0, 0.0, tol, until="touchdown")
    double = double_support(model, 0.0, touchdown_foot(model, first.end), first.end, first.t1, tol)
    return midpoint_vertical_velocity(double)


def apex_height_range(model: SlipModel, energy: float) -> tuple[float, float]:
    """Heights [m] at which a VLO exists at this energy: (r0 sin alpha_TD, min(r0, z_max))."""
    lo, hi = model.touchdown_height, model.rest_length
    if model.apex_energy(hi, 0.0) >= energy:
        if model.apex_energy(lo, 0.0) >= energy:
            return lo, lo
        hi = brentq(lambda z: model.apex_energy(z, 0.0) - energy, lo, hi, xtol=1e-14)
    return lo, hi


def symmetric_apex_heights(model: SlipModel, energy: float, tol: Tolerances, samples: int = 40) -> list[float]:
    """VLO heights y* [m] of the symmetric periodic gaits at this energy (scan of ``samples`` heights, brentq)."""
    lo, hi = apex_height_range(model, energy)
    if hi - lo < 1e-9:
        return []
    margin = 1e-6 * (hi - lo)
    heights = np.linspace(lo + margin, hi - margin, samples)

    def residual(y: float) -> float:
        try:
            return symmetry_residual(model, y, energy, tol)
        except SimulationError:
            return math.nan

    values = [residual(y) for y in heights]
    roots = []
    for a, b, fa, fb in zip(heights[:-1], heights[1:], values[:-1], values[1:]):
        if math.isfinite(fa) and math.isfinite(fb) and fa * fb <= 0.0:
            try:
                roots.append(float(brentq(residual, a, b, xtol=1e-14, rtol=1e-14)))
            except ValueError:        # a failure inside the bracket: no root there
                continue
    return roots


@dataclass
class SlipGait:
    """A periodic SLIP walking gait and its stability.

    Attributes:
        model: The model (with its touch-down angle).
        energy: E [J].
        fixed_point: u* = (z, z') at VLO [m, m/s].
        apex_speed: x' at VLO [m/s].
        residual: |P(u*) - u*|_inf [m, m/s].
        jacobian: J = DP(u*) (2, 2).
        eigenvalues: Of J (complex), by decreasing magnitude.
        step_length: Distance between successive footholds [m].
        step_time: Duration of one step [s].
        double_support_time: Duration of the double support [s].
        fd_step: Central-difference step used for J [m, m/s].
    """

    model: SlipModel
    energy: float
    fixed_point: np.ndarray
    apex_speed: float
    residual: float
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    step_length: float
    step_time: float
    double_support_time: float
    fd_step: float
    phases: list[Phase] = field(default_factory=list, repr=False)

    @property
    def spectral_radius(self) -> float:
        """max |lambda| of J."""
        return float(np.max(np.abs(self.eigenvalues)))

    @property
    def stable(self) -> bool:
        """Both eigenvalues inside the unit circle."""
        return self.spectral_radius < 1.0

    @property
    def speed(self) -> float:
        """Mean forward speed, step length / step time [m/s]."""
        return self.step_length / self.step_time

    @property
    def geyer_slope(self) -> float:
        """dy'/dy of Geyer's 1-D apex map (the map restricted to z' = 0), J[0, 0]."""
        return float(self.jacobian[0, 0])


def analyse_gait(model: SlipModel, height: float, energy: float, tol: Tolerances,
                 fd_step: float = DEFAULT_STEP) -> SlipGait:
    """Jacobian, Newton polish and step data of the periodic gait through VLO (height, 0)."""
    P = lambda u: return_map(model, u, energy, tol)  # noqa: E731
    u0 = np.array([height, 0.0])
    jac = central_difference_jacobian(P, u0, fd_step)
    u, _, residual = newton_fixed_point(P, u0, jac, tol=1e-12, iterations=4)
    if not residual < 1e-8:
        raise InfeasibleError(f"Newton's method did not converge to a fixed point of the SLIP return map "
                              f"(residual {residual:.2e})", domain=SINGLE)
    if np.max(np.abs(u - u0)) > 1e-7:
        jac = central_difference_jacobian(P, u, fd_step)
    s_star = section_state(model, u, energy)
    phases = step_from_vlo(model, s_star, tol)
    eig = np.linalg.eigvals(jac)
    eig = eig[np.argsort(-np.abs(eig))]
    double = phases[1]
    return SlipGait(model, energy, u, float(s_star[2]), residual, jac, eig, double.feet[1] - double.feet[0],
                    phases[-1].t1, double.t1 - double.t0, fd_step, phases)


def gaits_at_energy(model: SlipModel, energy: float, tol: Tolerances, samples: int = 40,
                    fd_step: float = DEFAULT_STEP) -> list[SlipGait]:
    """All symmetric periodic gaits found at this energy, most stable first."""
    gaits = []
    for y in symmetric_apex_heights(model, energy, tol, samples):
        try:
            gaits.append(analyse_gait(model, y, energy, tol, fd_step))
        except (SimulationError, InfeasibleError):
            continue
    return sorted(gaits, key=lambda g: g.spectral_radius)


def _speed_residual(model: SlipModel, p: np.ndarray, speed: float, tol: Tolerances) -> np.ndarray:
    """(mid-double-support z', mean speed - target) [m/s] of the step from VLO (p[0], 0) at energy p[1]."""
    phases = step_from_vlo(model, section_state(model, np.array([p[0], 0.0]), p[1]), tol)
    return np.array([midpoint_vertical_velocity(phases[1]),
                     (phases[1].feet[1] - phases[1].feet[0]) / phases[-1].t1 - speed])


def gaits_at_speed(model: SlipModel, speed: float, tol: Tolerances, samples: int = 24,
                   fd_step: float = DEFAULT_STEP) -> list[SlipGait]:
    """Symmetric periodic gaits of mean forward speed ``speed`` [m/s], most stable first.

    Seeds: the symmetric gaits at the energies of VLO states (y, x' = speed) for six heights y
    between r0 sin alpha_TD and r0; from the three whose speed is nearest, Newton's method
    (``scipy.optimize.root``) solves symmetry and speed for (y, E).
    """
    seeds = []
    for y in np.linspace(model.touchdown_height, model.rest_length, 8)[1:-1]:
        energy = model.apex_energy(float(y), speed)
        for h in symmetric_apex_heights(model, energy, tol, samples):
            try:
                seeds.append((abs(_speed_residual(model, np.array([h, energy]), speed, tol)[1]), h, energy))
            except SimulationError:
                continue
    found: list[tuple[float, float]] = []
    for _, h, energy in sorted(seeds)[:3]:
        scale = np.array([1.0, model.mass * speed])      # E in units of m v [J per m/s]

        def fun(p: np.ndarray) -> np.ndarray:
            try:
                return _speed_residual(model, p * scale, speed, tol)
            except SimulationError:
                return np.array([1e3, 1e3])

        sol = root(fun, np.array([h, energy]) / scale, method="hybr", options={"xtol": 1e-13})
        p = sol.x * scale
        if np.max(np.abs(fun(sol.x))) < 1e-9 and not any(abs(p[0] - q[0]) < 1e-7 for q in found):
            found.append((float(p[0]), float(p[1])))
    gaits = []
    for h, energy in found:
        try:
            gaits.append(analyse_gait(model, h, energy, tol, fd_step))
        except (SimulationError, InfeasibleError):
            continue
    return sorted(gaits, key=lambda g: g.spectral_radius)


@dataclass
class PerturbationCheck:
    """A walk from u* + d_0, d_0 along the dominant eigenvector (real part), compared with J.

    Attributes:
        deviations: |u_n - u*| after n = 0..N steps [m, m/s].
        predicted: |J^n d_0|, the linearization's prediction.
        growth: (|c_N| / |c_0|)^(1/N) with c_n = V^-1 (u_n - u*) in J's eigenvector basis V
            (largest component); equals max |lambda| if the walk follows J.
        linear_error: max_n |u_n - u* - J^n d_0| / max_n |J^n d_0|.
    """

    deviations: np.ndarray
    predicted: np.ndarray
    growth: float
    linear_error: float


def perturbation_check(gait: SlipGait, tol: Tolerances, steps: int = 12, size: float = 1e-5,
                       limit: float = 1e-3) -> PerturbationCheck:
    """Walk up to ``steps`` steps from a perturbed fixed point and compare with the Jacobian.

    The walk stops early when the deviation exceeds ``limit`` (an unstable gait) or the walk fails.
    """
    w, V = np.linalg.eig(gait.jacobian)
    v = np.real(V[:, int(np.argmax(np.abs(w)))])
    d0 = size * v / np.linalg.norm(v)
    u, d_lin = gait.fixed_point + d0, d0.copy()
    dev, pred, err = [d0], [size], [0.0]
    for _ in range(steps):
        try:
            u = return_map(gait.model, u, gait.energy, tol)
        except SimulationError:
            break
        d_lin = gait.jacobian @ d_lin
        dev.append(u - gait.fixed_point)
        pred.append(float(np.linalg.norm(d_lin)))
        err.append(float(np.linalg.norm(dev[-1] - d_lin)))
        if np.linalg.norm(dev[-1]) > limit:
            break
    n = max(len(dev) - 1, 1)
    coords = np.abs(np.linalg.solve(V, np.array(dev).T))
    growth = float((np.max(coords[:, -1]) / np.max(coords[:, 0])) ** (1.0 / n))
    return PerturbationCheck(np.linalg.norm(np.array(dev), axis=1), np.array(pred), growth,
                             float(max(err) / max(pred)))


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


def phase_energies(model: SlipModel, phases: list[Phase], samples: int = 50) -> np.ndarray:
    """Energy [J] at ``samples`` instants of each phase (with that phase's legs on the ground)."""
    out = []
    for ph in phases:
        for ti in np.linspace(ph.t0, ph.t1, samples):
            out.append(model.energy(ph.solution(ti), ph.feet))
    return np.array(out)
