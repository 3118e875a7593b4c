"""The zero dynamics of an under-actuated domain that pivots on one point, in closed form.

Zhao Sect. V-A: "for the under-actuated domain, numerical integration of the zero dynamics
is required". With one point contact and one unactuated degree of freedom (AMBER2's
pre-impact domain on its toe) that integration is a quadrature: on PZ_v the configuration
is a function q(tau) of the state-based time (the reconstruction (43) with xi_1 =
p0 + v_hip tau), the velocity is tau_dot w(tau) with w = dq/dtau, and the angular momentum
about the contact, L = tau_dot a(tau), a = A(q) w, changes only by gravity, so
zeta = L^2 / 2 obeys

    zeta(tau) = zeta(tau_0) + int_{tau_0}^{tau} m g (x_com - x_contact) a dtau'

(:mod:`hzd_cli.model.zero_dynamics.hybrid_zero_dynamics` does the same for a whole single-domain step).
The domain is swept to a given end time tau_1 (its guard height there is the caller's
equality: a smooth function of the parameters, which "the first zero of the guard" is
not), with tau_dot from zeta there. The domain completes iff zeta stays positive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InfeasibleError
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import (
    NODES,
    momentum_terms,
    work_antiderivative,
)
from hzd_cli.model.zero_dynamics.surface_point import (
    SurfaceConditions,
    SurfacePoints,
    velocity_output_value,
)


@dataclass(frozen=True)
class PivotSweep:
    """The domain's motion on PZ from tau_0 to tau_1.

    Attributes:
        tau_end: tau at the end [s].
        x_end: State at the end (2 nv,), in the domain's frame (contact at the origin).
        zeta_min: Smallest zeta = L^2/2 along the domain [kg^2 m^4/s^2] (> 0: it completes).
        zeta_start: zeta at tau_0.
        taus: Sample times (fractions of the domain) [s]; states: the states there (contact at the origin).
    """

    tau_end: float
    x_end: np.ndarray
    zeta_min: float
    zeta_start: float
    taus: np.ndarray
    states: list[np.ndarray]


class PivotZeroDynamics:
    """Closed-form zero dynamics of domain ``index`` of a system (one point contact, one free DOF)."""

    def __init__(self, system: HybridSystem, index: int) -> None:
        domain = system.domains[index]
        robot = system.robot
        if len(domain.contacts) != 1 or robot.description.contacts[domain.contacts[0]].type != "point" or \
                robot.nv - domain.n_constraints - len(domain.actuators) != 1 or domain.spec.guard[0] != "height":
            raise InfeasibleError("the closed-form zero dynamics need one point contact, one unactuated degree of "
                                  "freedom and a height guard", domain=domain.name)
        self.system, self.index, self.robot = system, index, robot
        self.points = SurfacePoints(system)
        self.contact = robot.description.contacts[domain.contacts[0]].point
        self.guesses: dict[str, np.ndarray] = {}

    def _state(self, key: str, gait: Gait, p0: float, cond: SurfaceConditions, guess: np.ndarray) -> np.ndarray:
        q = self.points.configuration(self.index, gait, p0, cond, self.guesses.get(key, guess))
        self.guesses[key] = q
        return q

    def _momentum_terms(self, gait: Gait, p0: float, q: np.ndarray) -> tuple[np.ndarray, float, float]:
        """w = dq/dtau, a = A(q) w and the gravity torque m g (x_com - x_contact) at q."""
        w = self.points.velocity(self.index, gait, p0, q, SurfaceConditions(speed=gait.v_hip))
        return (w, *momentum_terms(self.robot, self.contact, q, w))

    def sweep(self, gait: Gait, p0: float, q_start: np.ndarray, tau_dot_start: float, hip_end: float,
              fractions: np.ndarray) -> PivotSweep:
        """From q_start (on PZ, tau_dot given) to xi_1 = hip_end [m]; samples at ``fractions`` of the domain."""
        q_minus = self._state("end", gait, p0, SurfaceConditions(hip=hip_end), q_start)
        tau0 = (velocity_output_value(self.robot, gait, q_start) - p0) / gait.v_hip
        tau1 = (hip_end - p0) / gait.v_hip
        if not tau1 > tau0:
            raise InfeasibleError(f"the domain would end before it starts (tau {tau1:.4f} <= {tau0:.4f} s)",
                                  domain=self.system.domains[self.index].name)
        _, a0, _ = self._momentum_terms(gait, p0, q_start)
        zeta0 = 0.5 * (a0 * tau_dot_start) ** 2
        nodes, _ = np.polynomial.legendre.leggauss(NODES)
        half = 0.5 * (tau1 - tau0)
        integrand, q = [], q_start
        for k, node in enumerate(nodes):
            hip = p0 + gait.v_hip * (tau0 + half * (node + 1.0))
            q = self._state(f"node{k}", gait, p0, SurfaceConditions(hip=hip), q)
            _, a, torque = self._momentum_terms(gait, p0, q)
            integrand.append(torque * a)
        work = work_antiderivative(nodes, np.asarray(integrand))
        zeta = zeta0 + half * work(np.linspace(-1.0, 1.0, 4 * NODES))
        taus, states = tau0 + (tau1 - tau0) * np.asarray(fractions, dtype=float), []
        q = q_start
        for k, tau in enumerate(taus):
            q = q_minus if tau >= tau1 else self._state(f"sample{k}", gait, p0,
                                                        SurfaceConditions(hip=p0 + gait.v_hip * tau), q)
            states.append(self._velocity_state(gait, p0, q, zeta0 + half * work(2.0 * (tau - tau0) / (tau1 - tau0)
                                                                                - 1.0), np.sign(a0 * tau_dot_start)))
        x_end = states[-1] if taus[-1] >= tau1 else self._velocity_state(gait, p0, q_minus, float(zeta[-1]),
                                                                          np.sign(a0 * tau_dot_start))
        return PivotSweep(tau1, x_end, float(np.min(zeta)), zeta0, taus, states)

    def _velocity_state(self, gait: Gait, p0: float, q: np.ndarray, zeta: float, sign: float) -> np.ndarray:
        """(q, tau_dot w) with L = sign sqrt(2 zeta) = tau_dot a."""
        w, a, _ = self._momentum_terms(gait, p0, q)
        tau_dot = sign * np.sqrt(max(2.0 * zeta, 0.0)) / a
        return np.concatenate([q, tau_dot * w])
