"""Closed-form hybrid zero dynamics of a one-degree-of-under-actuation step.

With a point stance contact and one unactuated degree of freedom (the kneed biped
without ankle torque, Ames Sect. 6), the zero dynamics Z_alpha are one second-order
system. Along Z_alpha the configuration is a function of tau (reconstruction (43)) and
the velocity is tau_dot w(tau), w = dq/dtau. The angular momentum about the stance
contact, L = tau_dot a(tau) with a = A(q) w, changes only by gravity,
dL/dt = m g (x_com - x_contact), so zeta = L^2 / 2 obeys

    zeta(tau) = zeta+ + W(tau),   W(tau) = int_0^tau m g (x_com - x_contact) a dtau'

(a Gauss-Legendre quadrature: no ODE), and the impact maps L- to L+ = delta L- (angular momentum about
the new contact is conserved through impact). A step is periodic iff
(1 - delta^2) zeta- = W(tau_end), stable iff delta^2 < 1, and it completes iff zeta stays
positive (the classical restricted Poincare map, Westervelt et al. 2003).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints, PHZDPoint

#: Gauss-Legendre nodes along the step: the integrand is analytic in tau, so the rule converges
#: spectrally (measured on subject 1: 12 nodes 3e-9, 16 nodes 1e-12 relative to 32 nodes).
NODES = 16
GRAVITY = 9.81


def angular_momentum_about(robot, q: np.ndarray, v: np.ndarray, point: np.ndarray) -> float:
    """y-component of the angular momentum about a world point (x, z) [kg m^2/s] (Pinocchio)."""
    data = robot.dynamics_data
    momentum = pin.computeCentroidalMomentum(robot.model, data, q, v)
    com = pin.centerOfMass(robot.model, data, q)
    r = com - np.array([point[0], 0.0, point[1]])
    return float(momentum.angular[1] + np.cross(r, momentum.linear)[1])


def momentum_terms(robot, contact_point: str, q: np.ndarray, w: np.ndarray) -> tuple[float, float]:
    """a = angular momentum about a contact point of the velocity w [kg m^2/s per unit tau_dot], and
    the gravity torque about it, m g (x_com - x_contact) [N m]: the integrand of W is their product."""
    contact = robot.point_position(q, contact_point)
    a = angular_momentum_about(robot, q, w, contact)
    x_com = pin.centerOfMass(robot.model, robot.dynamics_data, q)[0]
    return a, robot.total_mass * GRAVITY * (x_com - contact[0])


def work_antiderivative(nodes: np.ndarray, integrand: np.ndarray) -> np.polynomial.legendre.Legendre:
    """The antiderivative (zero at -1) of the Legendre series interpolating the integrand at the nodes."""
    series = np.polynomial.legendre.Legendre.fit(nodes, integrand, len(nodes) - 1, domain=[-1.0, 1.0])
    return series.integ(lbnd=-1.0)


def step_duration(momenta: np.ndarray, zetas: np.ndarray, weights: np.ndarray, tau_end: float, sign: float) -> float:
    """T = tau_end / 2 sum_k omega_k a_k / (sign sqrt(2 zeta_k)) [s] over the Gauss nodes (inf if a zeta_k <= 0).

    Args:
        momenta: a_k = dL/dtau_dot at the nodes [kg m^2]; zetas: zeta(tau_k) [kg^2 m^4/s^2];
        weights: the Gauss weights omega_k; sign: sign of L along the step.
    """
    if np.min(zetas) <= 0.0:
        return float("inf")
    return float(0.5 * tau_end * weights @ (momenta / (sign * np.sqrt(2.0 * zetas))))


@dataclass(frozen=True)
class RestrictedPoincare:
    """The restricted Poincare map zeta- -> delta^2 zeta- + W of a gait.

    Attributes:
        delta: L+ / L- through the impact.
        work: W(tau_end) [kg^2 m^4 / s^2] (twice the kinetic-energy-like scale of zeta).
        zeta_minus: zeta at the gait's pre-impact state (L- of vartheta_dot).
        zeta_min: Smallest zeta along the step from zeta+ = delta^2 zeta_minus.
        duration: The step's time [s] from zeta+, T = int a(tau) / L(tau) dtau with L = sign(L-) sqrt(2 zeta(tau))
            (tau_dot = L / a): tau is the hip's travel over v_hip, so a hip that slows makes T longer than
            tau_end; inf where zeta reaches 0 at a node (the robot stops).
        configurations, velocities: q and w = dq/dtau [1/s] at the Gauss nodes (NODES of (nv,)), for the
            derivatives (:mod:`hzd_cli.model.zero_dynamics.restricted_map_sensitivity`).
    """

    delta: float
    work: float
    zeta_minus: float
    zeta_min: float
    duration: float = float("nan")
    configurations: tuple[np.ndarray, ...] = field(default=(), repr=False, compare=False)
    velocities: tuple[np.ndarray, ...] = field(default=(), repr=False, compare=False)

    @property
    def periodicity(self) -> float:
        """(1 - delta^2) zeta- - W, zero for a periodic step."""
        return (1.0 - self.delta**2) * self.zeta_minus - self.work

    @property
    def eigenvalue(self) -> float:
        """Derivative of the restricted map, delta^2 (stable iff < 1)."""
        return self.delta**2


def why_not_closed_form(system: HybridSystem) -> str | None:
    """Why the restricted map of this cycle has no closed form (None if it has: one domain, one point
    contact, one unactuated degree of freedom)."""
    domain = system.domains[0]
    if len(system) != 1 or len(domain.contacts) != 1 or \
            system.robot.description.contacts[domain.contacts[0]].type != "point":
        return "the closed-form zero dynamics need one domain with one point contact"
    if system.robot.nv - domain.n_constraints - len(domain.actuators) != 1:
        return "the closed-form zero dynamics need exactly one unactuated degree of freedom"
    return None


class HybridZeroDynamics:
    """Restricted Poincare map of a single-domain under-actuated gait with a point contact."""

    def __init__(self, system: HybridSystem, constraints: PHZDConstraints | None = None) -> None:
        reason = why_not_closed_form(system)
        if reason is not None:
            raise ValueError(reason)
        domain = system.domains[0]
        self.system = system
        self.robot = system.robot
        self.constraints = constraints or PHZDConstraints(system)
        self.contact_point = system.robot.description.contacts[domain.contacts[0]].point
        self._guesses: list[np.ndarray] | None = None

    def restricted_map(self, gait: Gait, point: PHZDPoint) -> RestrictedPoincare:
        """delta, W and zeta along the step of the PHZD point of a gait (with q and w at the Gauss nodes)."""
        robot = self.robot
        tau_start = point.tau_start
        nodes, weights = np.polynomial.legendre.leggauss(NODES)
        taus = 0.5 * point.tau_end * (nodes + 1.0)
        integrand, momenta, q = [], [], point.q_plus.copy()
        guesses = self._guesses if self._guesses is not None and len(self._guesses) == NODES else None
        configurations, velocities = [], []
        for k, tau in enumerate(taus):
            q = self.constraints.configuration_along(gait, float(tau), tau_start, q, guesses[k] if guesses else None)
            configurations.append(q)
            w = self.constraints.zero_dynamics_velocity(q, gait, tau_start, gait.v_hip)  # dq/dtau (tau_dot = 1)
            velocities.append(w)
            a, torque = momentum_terms(robot, self.contact_point, q, w)
            integrand.append(torque * a)
            momenta.append(a)
        self._guesses = configurations
        integrand = np.asarray(integrand)
        work = float(0.5 * point.tau_end * weights @ integrand)
        # W(tau) on a dense grid: integrate the interpolating Legendre series of the integrand
        antiderivative = work_antiderivative(nodes, integrand)
        cumulative = 0.5 * point.tau_end * antiderivative(np.linspace(-1.0, 1.0, 4 * NODES))
        contact_minus = robot.point_position(point.q_minus, self.contact_point)
        l_minus = angular_momentum_about(robot, point.q_minus, point.v_minus, contact_minus)
        contact_plus = robot.point_position(point.q_plus, self.contact_point)
        l_plus = angular_momentum_about(robot, point.q_plus, point.v_plus, contact_plus)
        delta = l_plus / l_minus
        zeta_minus = 0.5 * l_minus**2
        zeta_plus = delta**2 * zeta_minus
        duration = step_duration(np.asarray(momenta), zeta_plus + 0.5 * point.tau_end * antiderivative(nodes),
                                 weights, point.tau_end, np.sign(l_minus))
        return RestrictedPoincare(delta, work, zeta_minus, float(zeta_plus + np.min(cumulative)), duration,
                                  tuple(configurations), tuple(velocities))

