"""Exact first derivatives of the restricted Poincare map in the gait parameters.

x = gait.vector() = (v_hip, alpha) (n,). :meth:`HybridZeroDynamics.restricted_map
<hzd_cli.model.zero_dynamics.hybrid_zero_dynamics.HybridZeroDynamics.restricted_map>` (Ames 2011
Sect. 6; Westervelt et al. 2003, the restricted Poincare map rho(zeta-) = delta^2 zeta- + W) is
closed form in x, so its derivative is the chain rule through:

* L- = A(q-) v-, L+ = A(q+) v+: the angular momentum about the stance contact, with A(q) the
  angular-momentum row about the contact and dL = (d(A v)/dq) dq + A dv; the point's dq-/dx,
  dv-/dx, dq+/dx, dv+/dx come from :func:`~hzd_cli.model.zero_dynamics.phzd_sensitivity.point_sensitivity`,
  d(A v)/dq from Pinocchio's ``computeCentroidalDynamicsDerivatives`` (centroidal momentum h_G and
  its q-derivative) and the contact point's Jacobian: L_c = h_G,ang,y + ((x_com - x_c) x h_G,lin)_y;
* delta = L+ / L-, zeta- = L-^2 / 2;
* the Gauss-Legendre nodes tau_k = f_k tau_end(x), f_k = (s_k + 1) / 2: each node's
  configuration solves G(q, x) = [c(q); y_a2(q) - y_d2(tau_k, alpha); y_sa(q) - tau_start - v_hip tau_k] = 0
  (the reconstruction (43), as for the clearance rows), so dq_k/dx = -G_q^-1 G_x with G_x through
  tau_k(x) and tau_start(x);
* w_k = dq/dtau at the node solves G_q w = -G_tau = [0; y_d2'(tau_k); v_hip]; differentiating,
  G_q dw_k/dx = [0; y_d2''(tau_k) dtau_k/dx + d y_d2'/d alpha; e_v] - (d(G_q w)/dq) dq_k/dx, with
  d(G_q w)/dq the d(J w)/dq of the contact and output jets
  (:class:`~hzd_cli.model.robot.motion_kinematics.MotionKinematics` at (q_k, w_k));
* a_k = A(q_k) w_k and the gravity torque m g (x_com - x_c)(q_k), whose q-derivative is m g times
  the x rows of the CoM and contact Jacobians;
* W = tau_end / 2 sum_k omega_k torque_k a_k and W(tau) on the dense grid, linear in the node values;
* zeta_min = zeta+ + min_j W(tau_j) on the dense grid: the derivative of the grid's smallest value
  is that of its argmin j* (exact wherever the argmin is unique, as the envelope theorem gives for
  the minimum over a finite set; at a tie it is one of the one-sided derivatives);
* the duration T = tau_end / 2 sum_k omega_k a_k / L_k, L_k = sign sqrt(2 zeta_k), zeta_k = zeta+ + W(tau_k)
  (W at the nodes, linear in the node values like the grid's): dT = dtau_end / 2 sum omega_k a_k / L_k
  + tau_end / 2 sum omega_k (da_k / L_k - a_k / L_k^3 dzeta_k).

Every derivative is a row (n,) in x; tests/model/zero_dynamics/test_restricted_map_sensitivity.py
compares them with central differences of the restricted map.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.derivative_model import derivative_model
from hzd_cli.model.robot.motion_kinematics import MotionKinematics
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import (
    GRAVITY,
    HybridZeroDynamics,
    RestrictedPoincare,
    work_antiderivative,
)
from hzd_cli.model.zero_dynamics.phzd import PHZDPoint
from hzd_cli.model.zero_dynamics.phzd_sensitivity import (
    PHZDSensitivity,
    parameter_columns,
    parameter_jacobians,
    position_rows,
    surface_jacobian,
    surface_parameter_jacobian,
)


@dataclass(frozen=True)
class RestrictedMapSensitivity:
    """d/dx of the quantities of a :class:`RestrictedPoincare`, each (n,).

    Attributes:
        delta: d(L+/L-)/dx [1].
        work: dW(tau_end)/dx [kg^2 m^4/s^2].
        zeta_minus: d(L-^2/2)/dx [kg^2 m^4/s^2].
        zeta_min: d zeta_min/dx at the dense grid's argmin [kg^2 m^4/s^2].
        duration: dT/dx [s].
    """

    delta: np.ndarray
    work: np.ndarray
    zeta_minus: np.ndarray
    zeta_min: np.ndarray
    duration: np.ndarray


@dataclass(frozen=True)
class ContactMomentum:
    """The angular momentum about a contact point at (q, v) and the gravity torque about it.

    Attributes:
        value: L = A(q) v [kg m^2/s] (y-component, world frame).
        dq: d(A(q) v)/dq at fixed v (nv,).
        dv: A(q) = dL/dv (nv,) [kg m^2].
        torque: m g (x_com - x_c) [N m].
        torque_q: its q-derivative (nv,) [N m per unit of q].
    """

    value: float
    dq: np.ndarray
    dv: np.ndarray
    torque: float
    torque_q: np.ndarray


def contact_momentum(robot, kin: MotionKinematics, contact_point: str) -> ContactMomentum:
    """L_c = h_ang,y + r_z p_x - r_x p_z with r = com - c and (p, h_ang) the centroidal momentum h_G (Pinocchio's
    centroidal dynamics derivatives at (kin.q, kin.v): dh_G/dq and A_G = dh_G/dv), c the contact point of ``kin``."""
    dm = derivative_model(robot)
    dh_dq, _, _, A_g = pin.computeCentroidalDynamicsDerivatives(dm.model, dm.com_data, kin.q, kin.v,
                                                                 np.zeros(robot.nv))
    h = dm.com_data.hg.vector
    com = dm.com_data.com[0]
    cx, cz = kin.point(contact_point)
    mass = dm.total_mass
    rx, rz = com[0] - cx.value, com[2] - cz.value
    jrx, jrz = A_g[0] / mass - cx.J, A_g[2] / mass - cz.J             # d r / dq (nv,)
    value = h[4] + rz * h[0] - rx * h[2]
    dq = dh_dq[4] + jrz * h[0] + rz * dh_dq[0] - jrx * h[2] - rx * dh_dq[2]
    dv = A_g[4] + rz * A_g[0] - rx * A_g[2]
    return ContactMomentum(float(value), dq, dv, mass * GRAVITY * rx, mass * GRAVITY * jrx)


def momentum_sensitivity(robot, contact_point: str, q: np.ndarray, v: np.ndarray, dq: np.ndarray,
                         dv: np.ndarray) -> tuple[float, np.ndarray]:
    """L about the contact at (q, v) and dL/dx = (d(A v)/dq) dq/dx + A dv/dx (n,), given dq/dx, dv/dx (nv, n)."""
    m = contact_momentum(robot, MotionKinematics(robot, q, v, np.zeros(robot.nv)), contact_point)
    return m.value, m.dq @ dq + m.dv @ dv


@dataclass(frozen=True)
class NodeSensitivity:
    """One Gauss node's integrand torque * a, its momentum a and their x-derivatives.

    Attributes:
        integrand: m g (x_com - x_c) a at the node, the integrand of W [kg^2 m^4/s^3].
        d_integrand: its derivative (n,).
        momentum: a = A(q_k) w_k [kg m^2]; d_momentum: its derivative (n,).
    """

    integrand: float
    d_integrand: np.ndarray
    momentum: float
    d_momentum: np.ndarray


def node_sensitivity(zero_dynamics: HybridZeroDynamics, gait: Gait, q: np.ndarray, w: np.ndarray, tau: float,
                     dtau: np.ndarray, dtau_start: np.ndarray, alpha_rows: dict[str, tuple[np.ndarray, np.ndarray]]
                     ) -> NodeSensitivity:
    """The derivatives at one node (module docstring), given q_k and w_k solved by the map.

    Args:
        tau: tau_k [s]; dtau: d tau_k/dx (n,); dtau_start: d tau_start/dx (n,).
        alpha_rows: Per output, (d y_d/d alpha, d y_d'/d alpha) at tau_k, (n_params,) each.
    """
    robot, constraints = zero_dynamics.robot, zero_dynamics.constraints
    kin = MotionKinematics(robot, q, w, np.zeros(robot.nv))
    keep = position_rows(constraints)
    contacts = kin.contact_terms(constraints.domain.contacts)
    G_q = surface_jacobian(gait, contacts.jacobian[keep], kin)
    G_x = surface_parameter_jacobian(gait, tau, dtau, dtau_start, {k: v[0] for k, v in alpha_rows.items()}, len(keep))
    dq = -np.linalg.solve(G_q, G_x)
    Gw_q = np.vstack([contacts.velocity_q[keep], *[output(name)(kin).rate_q[None, :] for name in gait.outputs],
                      output(gait.velocity_output)(kin).rate_q[None, :]])       # d(G_q w)/dq at fixed w
    rhs = np.zeros_like(G_x)
    for i, (name, cols) in enumerate(parameter_columns(gait).items()):
        rhs[len(keep) + i] = gait.function(name).derivatives(tau, gait.params[name])[2] * dtau
        rhs[len(keep) + i, cols] += alpha_rows[name][1]
    rhs[-1, 0] = 1.0
    dw = np.linalg.solve(G_q, rhs - Gw_q @ dq)
    m = contact_momentum(robot, kin, zero_dynamics.contact_point)
    a, da = m.value, m.dq @ dq + m.dv @ dw
    return NodeSensitivity(m.torque * a, m.torque_q @ dq * a + m.torque * da, a, da)


@lru_cache(maxsize=4)
def grid_weights(nodes: int) -> np.ndarray:
    """M (4 nodes, nodes) with W(tau_j) = tau_end / 2 (M @ integrand)_j on the map's dense grid (the antiderivative of
    the interpolating Legendre series is linear in the node values)."""
    return antiderivative_weights(nodes, np.linspace(-1.0, 1.0, 4 * nodes))


@lru_cache(maxsize=4)
def node_weights(nodes: int) -> np.ndarray:
    """M (nodes, nodes) with W(tau_k) = tau_end / 2 (M @ integrand)_k at the Gauss nodes themselves."""
    return antiderivative_weights(nodes, np.polynomial.legendre.leggauss(nodes)[0])


def antiderivative_weights(nodes: int, points: np.ndarray) -> np.ndarray:
    """M (points, nodes) with W(tau(s_j)) = tau_end / 2 (M @ integrand)_j at the points s_j of [-1, 1]."""
    s, _ = np.polynomial.legendre.leggauss(nodes)
    return np.stack([work_antiderivative(s, unit)(points) for unit in np.eye(nodes)], axis=1)


def restricted_map_sensitivity(zero_dynamics: HybridZeroDynamics, gait: Gait, point: PHZDPoint,
                               r: RestrictedPoincare, s: PHZDSensitivity) -> RestrictedMapSensitivity:
    """d(delta, W, zeta-, zeta_min)/dx of r = zero_dynamics.restricted_map(gait, point), with s the point's sensitivity.

    Uses the node configurations and velocities the map solved (r.configurations, r.velocities).
    """
    robot, contact = zero_dynamics.robot, zero_dynamics.contact_point
    l_minus, dl_minus = momentum_sensitivity(robot, contact, point.q_minus, point.v_minus, s.q_minus, s.v_minus)
    l_plus, dl_plus = momentum_sensitivity(robot, contact, point.q_plus, point.v_plus, s.q_plus, s.v_plus)
    delta = l_plus / l_minus
    nodes, weights = np.polynomial.legendre.leggauss(len(r.configurations))
    fractions = 0.5 * (nodes + 1.0)
    alpha = parameter_jacobians(gait, fractions * point.tau_end)
    integrand, d_integrand, momenta, d_momenta = [], [], [], []
    for k, (f, q, w) in enumerate(zip(fractions, r.configurations, r.velocities)):
        node = node_sensitivity(zero_dynamics, gait, q, w, float(f * point.tau_end), f * s.tau_end, s.tau_start,
                                {name: (j[0][k], j[1][k]) for name, j in alpha.items()})
        integrand.append(node.integrand)
        d_integrand.append(node.d_integrand)
        momenta.append(node.momentum)
        d_momenta.append(node.d_momentum)
    integrand, d_integrand = np.asarray(integrand), np.asarray(d_integrand)
    d_work = 0.5 * s.tau_end * (weights @ integrand) + 0.5 * point.tau_end * weights @ d_integrand
    M = grid_weights(len(nodes))
    j = int(np.argmin(M @ integrand))
    d_cumulative = 0.5 * s.tau_end * (M[j] @ integrand) + 0.5 * point.tau_end * M[j] @ d_integrand
    d_duration = duration_sensitivity((point.tau_end, s.tau_end), (0.5 * l_plus**2, l_plus * dl_plus),
                                      (np.asarray(momenta), np.asarray(d_momenta)), (integrand, d_integrand),
                                      float(np.sign(l_minus)))
    return RestrictedMapSensitivity((dl_plus - delta * dl_minus) / l_minus, d_work, l_minus * dl_minus,
                                    l_plus * dl_plus + d_cumulative, d_duration)


def duration_sensitivity(tau_end: tuple[float, np.ndarray], zeta_plus: tuple[float, np.ndarray],
                         momenta: tuple[np.ndarray, np.ndarray], integrand: tuple[np.ndarray, np.ndarray],
                         sign: float) -> np.ndarray:
    """dT/dx (n,) of the step's duration (module docstring). Each argument is (value, d value/dx): tau_end [s],
    zeta+, the nodes' a_k and the nodes' W integrand ((K,) and (K, n)); sign: that of L along the step.
    Zero where zeta reaches 0 at a node (the hip stops and T is infinite, as the map reports it)."""
    (t, dt), (z0, dz0), (a, da), (f, df) = tau_end, zeta_plus, momenta, integrand
    weights = np.polynomial.legendre.leggauss(a.size)[1]
    N = node_weights(a.size)
    zetas = z0 + 0.5 * t * (N @ f)
    if np.min(zetas) <= 0.0:
        return np.zeros_like(dt)
    d_zetas = dz0[None, :] + 0.5 * np.outer(N @ f, dt) + 0.5 * t * (N @ df)
    L = sign * np.sqrt(2.0 * zetas)
    d_terms = da / L[:, None] - (a / L**3)[:, None] * d_zetas
    return 0.5 * dt * (weights @ (a / L)) + 0.5 * t * (weights @ d_terms)
