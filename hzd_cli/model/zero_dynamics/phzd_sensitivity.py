"""Exact first derivatives of Theorem 1's point and constraints in the gait parameters.

x = gait.vector() = (v_hip, alpha_1, ..., alpha_N), n entries. Everything in
:class:`~hzd_cli.model.zero_dynamics.phzd.PHZDConstraints` is closed form in x, through
implicit equations, so the chain rule with the implicit function theorem gives every
derivative (no difference quotients):

* (23) vartheta(x): F(q, x) = [c(q); y_a2(R q) - y_d2(0, alpha); h(q)] = 0, so
  dq-/dx = -F_q^-1 F_x with F_q the Newton Jacobian of (23);
* tau_start = y_sa(R q-) (Ames (15));
* (24)-(26) vartheta_dot(x): g(q, v, x) = [Jc(q) v; d/dt y2(q, v); J_sa(q) v - v_hip] = 0,
  dv-/dx = -Y^-1 (g_q dq-/dx + g_s dtau_start/dx + g_x) with Y = dg/dv, and g_q from the
  Taylor jets of the outputs (:mod:`hzd_cli.model.robot.motion_kinematics`: d(J v)/dq);
* the impact (4): M(q)(v+ - v-) = Jc(q)^T Lambda, Jc(q) v+ = 0, differentiated with
  :func:`hzd_cli.model.dynamics.residuals.impact_residual` (d(M w)/dq, d(Jc^T Lambda)/dq);
* the relabelling q+ = R q-, v+ -> R v+ (8);
* (C1) y2(q-), (C2) d/dt y2(q+, v+), (C2') d/dt y_sa(q+, v+) - v_hip, (C3) dh/dt(q-, v-),
  tau(vartheta), the normal impulse, the trailing foot's lift speed and the step length;
* the swing-foot clearance on PZ_alpha at tau_k = f tau(vartheta) (reconstruction (43)):
  G(q, x) = [c(q); y_a2(q) - y_d2(tau_k, alpha); y_sa(q) - tau_start - v_hip tau_k] = 0.

Every derivative is a row (n,) or a matrix (rows, n) in x. tests/model/zero_dynamics compares
them with central differences of the closed-form constraints.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.residuals import impact_residual
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.taylor_jet import TaylorJet, apply
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.motion_kinematics import MotionKinematics
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints, PHZDPoint


@dataclass(frozen=True)
class PHZDSensitivity:
    """d/dx of the quantities of a :class:`PHZDPoint`, x = gait.vector() (n,).

    Attributes:
        q_minus, v_minus: dvartheta/dx, dvartheta_dot/dx (nv, n).
        q_plus, v_plus: d/dx of the post-impact state after relabelling (nv, n).
        tau_start: d y_sa(R vartheta)/dx (n,) [m].
        tau_end: d tau(vartheta)/dx (n,) [s].
        c1, c2: d(C1)/dx, d(C2)/dx (outputs, n).
        c2_full: d(C2')/dx (n,).
        c3: d(dh/dt)/dx (n,) [m/s].
        normal_impulse: d/dx of the impact's vertical impulse on the new stance contact (n,) [N s].
        trailing_lift: d/dx of the trailing foot's vertical speed after the reset (n,) [m/s].
        step_length: d/dx of the swing point ahead of the stance contact at impact (n,) [m].
    """

    q_minus: np.ndarray
    v_minus: np.ndarray
    q_plus: np.ndarray
    v_plus: np.ndarray
    tau_start: np.ndarray
    tau_end: np.ndarray
    c1: np.ndarray
    c2: np.ndarray
    c2_full: np.ndarray
    c3: np.ndarray
    normal_impulse: np.ndarray
    trailing_lift: np.ndarray
    step_length: np.ndarray


@dataclass(frozen=True)
class _OutputTerms:
    """y_sa and the y2 jets at one state with the explicit partials of y2 and d/dt y2 in x and tau_start.

    Attributes:
        sa: Jet of y_sa.
        tau: Jet of tau = (y_sa - tau_start) / v_hip [s].
        y2: Jets of y_a2 - y_d2(tau) per output.
        value_x, rate_x: d y2/dx and d(d/dt y2)/dx at fixed (q, v, tau_start) (outputs, n).
        value_s, rate_s: the same in tau_start (outputs,).
    """

    sa: TaylorJet
    tau: TaylorJet
    y2: list[TaylorJet]
    value_x: np.ndarray
    rate_x: np.ndarray
    value_s: np.ndarray
    rate_s: np.ndarray


def parameter_columns(gait: Gait) -> dict[str, slice]:
    """Each position output's columns in x = gait.vector() (column 0 is v_hip)."""
    columns, k = {}, 1
    for name in gait.outputs:
        n = gait.function(name).n_params
        columns[name] = slice(k, k + n)
        k += n
    return columns


def parameter_jacobians(gait: Gait, times: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per output, d y_d/d alpha and d y_d'/d alpha at the times (K,), each (K, n_params): one call per output."""
    found = {}
    for name in gait.outputs:
        p0, p1, _ = gait.function(name).parameter_jacobians(np.asarray(times, dtype=float), gait.params[name])
        found[name] = (p0, p1)
    return found


def _output_terms(kin: MotionKinematics, gait: Gait, tau_start: float,
                  jacobians: dict[str, tuple[np.ndarray, np.ndarray]]) -> _OutputTerms:
    """Ames (15)-(16) as Taylor jets, with y2 = y_a2 - y_d2(tau(q), alpha) and its partials.

    With tau = (y_sa - s) / v and r = tau_dot = J_sa v / v:
    d y2/d alpha = -d y_d/d alpha, d y2/ds = y_d' / v, d y2/dv = y_d' tau / v;
    d ydot2/d alpha = -(d y_d'/d alpha) r, d ydot2/ds = y_d'' r / v, d ydot2/dv = (y_d'' tau + y_d') r / v.
    ``jacobians`` holds d y_d/d alpha and d y_d'/d alpha of each output at this state's tau, (n_params,) each.
    """
    v = gait.v_hip
    n = gait.vector().size
    sa = output(gait.velocity_output)(kin)
    tau = (sa - tau_start) * (1.0 / v)
    t, r = tau.value, tau.rate
    k = len(gait.outputs)
    value_x, rate_x, value_s, rate_s = np.zeros((k, n)), np.zeros((k, n)), np.zeros(k), np.zeros(k)
    y2 = []
    for i, (name, cols) in enumerate(parameter_columns(gait).items()):
        fn, a = gait.function(name), gait.params[name]
        yd, yd1, yd2 = fn.derivatives(t, a)
        y2.append(output(name)(kin) - apply(tau, yd, yd1, yd2, float(fn.d3(t, a))))
        p0, p1 = jacobians[name]
        value_x[i, cols], value_x[i, 0], value_s[i] = -p0, yd1 * t / v, yd1 / v
        rate_x[i, cols], rate_x[i, 0], rate_s[i] = -p1 * r, (yd2 * t + yd1) * r / v, yd2 * r / v
    return _OutputTerms(sa, tau, y2, value_x, rate_x, value_s, rate_s)


def _rate_total(jet: TaylorJet, dq: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """d(J(q) v)/dx = (d(J v)/dq) dq/dx + J dv/dx (n,)."""
    return jet.rate_q @ dq + jet.J @ dv


def point_sensitivity(constraints: PHZDConstraints, gait: Gait, p: PHZDPoint) -> PHZDSensitivity:
    """The derivatives of every quantity of p = constraints.point(gait) in x (module docstring)."""
    robot, domain = constraints.robot, constraints.domain
    R, nv, n = robot.relabel, robot.nv, gait.vector().size
    e0 = np.eye(1, n, 0)[0]
    zero = np.zeros(nv)
    guard = domain.spec.guard[1]
    kin_minus = MotionKinematics(robot, p.q_minus, p.v_minus, zero)
    kin_plus = MotionKinematics(robot, p.q_plus, p.v_plus, zero)
    contacts = kin_minus.contact_terms(domain.contacts)
    tau_plus = (output(gait.velocity_output)(kin_plus).value - p.tau_start) / gait.v_hip   # zero up to rounding
    jacobians = parameter_jacobians(gait, np.array([p.tau_end, tau_plus, 0.0]))
    before = _output_terms(kin_minus, gait, p.tau_start, {n: (j[0][0], j[1][0]) for n, j in jacobians.items()})
    after = _output_terms(kin_plus, gait, p.tau_start, {n: (j[0][1], j[1][1]) for n, j in jacobians.items()})

    # (23): the guard configuration; its output rows are evaluated at R q (q_plus = R q_minus)
    F_q = np.vstack([contacts.jacobian, *[output(name)(kin_plus).J[None, :] @ R for name in gait.outputs],
                     kin_minus.point(guard)[1].J[None, :]])
    F_x = np.zeros((nv, n))
    k = contacts.jacobian.shape[0]
    for i, (name, cols) in enumerate(parameter_columns(gait).items()):
        F_x[k + i, cols] = -jacobians[name][0][2]
    dq = -np.linalg.solve(F_q, F_x)
    ds = after.sa.J @ R @ dq

    # (24)-(26): the velocity on Z_alpha
    Y = np.vstack([contacts.jacobian, *[y.J[None, :] for y in before.y2], before.sa.J[None, :]])
    g_q = np.vstack([contacts.velocity_q, *[y.rate_q[None, :] for y in before.y2], before.sa.rate_q[None, :]])
    g_s = np.concatenate([np.zeros(k), before.rate_s, [0.0]])
    g_x = np.vstack([np.zeros((k, n)), before.rate_x, -e0[None, :]])
    dv = -np.linalg.solve(Y, g_q @ dq + np.outer(g_s, ds) + g_x)

    # (4): the plastic impact, with the contacts it establishes (the rows of p.impact)
    held = tuple(p.impact.rows)
    v_impact = p.impact.v_plus                    # before relabelling
    res = impact_residual(robot, p.q_minus, p.v_minus, v_impact, p.impact.impulse, held)
    impact_contacts = MotionKinematics(robot, p.q_minus, v_impact, zero).contact_terms(held)
    Jc = impact_contacts.jacobian
    kkt = np.block([[res.dr_dv_plus, res.dr_dimpulse], [Jc, np.zeros((Jc.shape[0], Jc.shape[0]))]])
    rhs = np.vstack([res.dr_dq @ dq + res.dr_dv_minus @ dv, impact_contacts.velocity_q @ dq])
    solution = -np.linalg.solve(kkt, rhs)
    dv_impact, dimpulse = solution[:nv], solution[nv:]
    dq_plus, dv_plus = R @ dq, R @ dv_impact

    role = p.impact_contact
    normal = dimpulse[p.impact.rows[role]][p.impact.normal[role]]
    tau = before.tau
    dtau_end = (tau.J @ dq - ds / gait.v_hip) - tau.value / gait.v_hip * e0
    c1 = np.stack([y.J @ dq for y in before.y2]) + np.outer(before.value_s, ds) + before.value_x
    c2 = np.stack([_rate_total(y, dq_plus, dv_plus) for y in after.y2]) + np.outer(after.rate_s, ds) + after.rate_x
    stance_point = robot.description.contacts[domain.contacts[0]].point
    step = (kin_minus.point(guard)[0].J - kin_minus.point(stance_point)[0].J) @ dq
    return PHZDSensitivity(dq, dv, dq_plus, dv_plus, ds, dtau_end, c1, c2,
                           _rate_total(after.sa, dq_plus, dv_plus) - e0,
                           _rate_total(kin_minus.point(guard)[1], dq, dv), normal,
                           _rate_total(kin_plus.point(guard)[1], dq_plus, dv_plus), step)


def position_rows(constraints: PHZDConstraints) -> list[int]:
    """Indices of the contact rows that fix a point of PZ_alpha (closures, every component of the first
    contact, the non-x components of the others), as in SurfacePoints.configuration, in the row order of
    :func:`~hzd_cli.model.dynamics.contact_dynamics.contact_constraints`."""
    robot, contacts = constraints.robot, constraints.domain.contacts
    keep, start = list(range(robot.closure_matrix.shape[0])), robot.closure_matrix.shape[0]
    for k, role in enumerate(contacts):
        for c, name in enumerate(CONTACT_TYPES[robot.description.contacts[role].type]):
            if k == 0 or name != "x":
                keep.append(start + c)
        start += len(CONTACT_TYPES[robot.description.contacts[role].type])
    return keep


def surface_jacobian(gait: Gait, positions: np.ndarray, kin) -> np.ndarray:
    """G_q (nv, nv) of G(q, x) = [c(q); y_a2(q) - y_d2(tau_k, alpha); y_sa(q) - tau_start - v_hip tau_k]
    (the reconstruction (43) at a fixed tau_k), given the rows ``positions`` = dc/dq of the contacts."""
    return np.vstack([positions, *[output(name)(kin).J[None, :] for name in gait.outputs],
                      output(gait.velocity_output)(kin).J[None, :]])


def surface_parameter_jacobian(gait: Gait, tau: float, dtau: np.ndarray, dtau_start: np.ndarray,
                               alpha_rows: dict[str, np.ndarray], k: int) -> np.ndarray:
    """G_x (nv, n) of the same G along tau_k(x) [s] and tau_start(x) [m]: the total x-derivative at fixed q.

    Args:
        dtau: d tau_k/dx (n,) [s]; dtau_start: d tau_start/dx (n,) [m].
        alpha_rows: Per output, d y_d/d alpha at tau_k (n_params,).
        k: Number of contact rows (the rows of G_x above the outputs, zero).
    """
    n = gait.vector().size
    G_x = np.zeros((k + len(gait.outputs) + 1, n))
    for i, (name, cols) in enumerate(parameter_columns(gait).items()):
        G_x[k + i] = -gait.function(name).derivatives(tau, gait.params[name])[1] * dtau
        G_x[k + i, cols] -= alpha_rows[name]
    G_x[-1] = -(dtau_start + gait.v_hip * dtau)
    G_x[-1, 0] -= tau
    return G_x


def clearance_sensitivity(constraints: PHZDConstraints, gait: Gait, p: PHZDPoint, sensitivity: PHZDSensitivity,
                          fractions: np.ndarray, configurations: list[np.ndarray]) -> np.ndarray:
    """d/dx of the swing point's height at tau_k = f_k tau(vartheta) on PZ_alpha, (K, n) [m].

    Args:
        fractions: f_k (K,).
        configurations: The configurations q_k that PHZDConstraints.swing_clearance solved (K of (nv,)).
    """
    robot, n = constraints.robot, gait.vector().size
    guard = constraints.domain.spec.guard[1]
    zero = np.zeros(robot.nv)
    keep = position_rows(constraints)
    jacobians = parameter_jacobians(gait, np.asarray(fractions, dtype=float) * p.tau_end)
    rows = []
    for j, (f, q) in enumerate(zip(fractions, configurations)):
        kin = RobotKinematics(robot, q, zero)
        G_q = surface_jacobian(gait, contact_constraints(kin, constraints.domain.contacts)[0][keep], kin)
        G_x = surface_parameter_jacobian(gait, float(f) * p.tau_end, float(f) * sensitivity.tau_end,
                                         sensitivity.tau_start, {k: v[0][j] for k, v in jacobians.items()}, len(keep))
        rows.append(kin.point(guard)[1].J @ -np.linalg.solve(G_q, G_x))
    return np.array(rows).reshape(len(rows), n)
