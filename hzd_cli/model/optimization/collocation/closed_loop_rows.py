"""The closed loop's controlled rows at one collocation point, with exact derivatives.

The human-inspired controller (Ames (17), Zhao (32)/(34)) makes the outputs of a domain obey

    y1 row (full and over actuation):  d/dt y1 + k1 y1 = 0,            y1 = d/dt y_sa - v_hip,
    y2 rows:                            yddot2 + 2 eps ydot2 + eps^2 y2 = 0,  y2 = y_a(q) - y_d(tau(q)),

with tau(q) = (y_sa(q) - p0) / v_hip (Zhao (28)). Imposed at every point with the point's
acceleration a, these rows make the transcribed motion the closed loop's own (the controller
picks u so that they hold), whatever state a domain is entered in. Derivatives: in (q, v, a)
through Taylor jets; in the gait's parameters (v_hip, each output's walking-function
parameters alpha_o) and in p0 by the chain rule through tau and the walking functions'
parameter Jacobians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.taylor_jet import apply
from hzd_cli.model.robot.motion_kinematics import MotionKinematics


def parameter_slices(gait: Gait) -> dict[str, slice]:
    """Where v_hip ('v_hip') and each position output's parameters lie in ``gait.vector()``."""
    slices, k = {"v_hip": slice(0, 1)}, 1
    for name in gait.outputs:
        n = gait.function(name).n_params
        slices[name] = slice(k, k + n)
        k += n
    return slices


@dataclass
class RowDerivatives:
    """Rows (r,) and their derivatives: in q, v, a (r, nv), in the gait vector (r, n_alpha), in p0 (r,)."""

    values: np.ndarray
    dq: np.ndarray
    dv: np.ndarray
    da: np.ndarray
    dalpha: np.ndarray
    dp0: np.ndarray


def controlled_rows(kins: list[MotionKinematics], gait: Gait, names: tuple[str, ...], p0: float, epsilon: float,
                    k1: float, uses_y1: bool) -> list[RowDerivatives]:
    """The rows of the module docstring at each kinematics' (q, v, a), y1 first when used, then
    ``names``; the walking functions are evaluated at all points at once."""
    nv, slices, V, eps = kins[0].robot.nv, parameter_slices(gait), gait.v_hip, epsilon
    s = [output(gait.velocity_output)(kin) for kin in kins]
    tau = [(sk - p0) * (1.0 / V) for sk in s]
    t = np.array([tk.value for tk in tau])
    td, tdd = np.array([tk.rate for tk in tau]), np.array([tk.acc for tk in tau])
    count, na = int(uses_y1) + len(names), gait.vector().size
    out = [RowDerivatives(np.zeros(count), np.zeros((count, nv)), np.zeros((count, nv)), np.zeros((count, nv)),
                          np.zeros((count, na)), np.zeros(count)) for _ in kins]
    if uses_y1:
        for o, sk in zip(out, s):
            o.values[0] = sk.acc + k1 * (sk.rate - V)
            o.dq[0], o.dv[0], o.da[0] = sk.acc_q + k1 * sk.rate_q, sk.acc_v + k1 * sk.J, sk.J
            o.dalpha[0, 0] = -k1
    for row, name in enumerate(names, start=int(uses_y1)):
        fn, a = gait.function(name), gait.params[name]
        f0, f1, f2, f3 = fn.value(t, a), fn.d1(t, a), fn.d2(t, a), fn.d3(t, a)
        G0, G1, G2 = fn.parameter_jacobians(t, a)
        dalpha = -(G2 * (td * td)[:, None] + G1 * tdd[:, None]) - 2.0 * eps * G1 * td[:, None] - eps * eps * G0
        dp0 = (f3 * td * td + f2 * tdd + 2.0 * eps * f2 * td + eps * eps * f1) / V
        dyd, dydd = -f1 * t / V, -(f2 * t * td + f1 * td) / V
        dyddd = -(f3 * t * td * td + 2.0 * f2 * td * td + f2 * t * tdd + f1 * tdd) / V
        dV = -(dyddd + 2.0 * eps * dydd + eps * eps * dyd)
        for k, (o, kin) in enumerate(zip(out, kins)):
            y = output(name)(kin) - apply(tau[k], f0[k], f1[k], f2[k], f3[k])
            o.values[row] = y.acc + 2.0 * eps * y.rate + eps * eps * y.value
            o.dq[row] = y.acc_q + 2.0 * eps * y.rate_q + eps * eps * y.J
            o.dv[row], o.da[row] = y.acc_v + 2.0 * eps * y.J, y.J
            o.dalpha[row, slices[name]] = dalpha[k]
            o.dalpha[row, 0] = dV[k]
            o.dp0[row] = dp0[k]
    return out


def surface_rows(kin: MotionKinematics, gait: Gait, names: tuple[str, ...], p0: float) -> tuple[RowDerivatives,
                                                                                                 RowDerivatives]:
    """y2 and its rate d/dt y2 of ``names`` at kin's state, with derivatives (the conditions of the
    partial zero dynamics surface PZ_v, Zhao (39): both vanish on it)."""
    nv, slices, V = kin.robot.nv, parameter_slices(gait), gait.v_hip
    s = output(gait.velocity_output)(kin)
    tau = (s - p0) * (1.0 / V)
    t, td = tau.value, tau.rate
    n, na = len(names), gait.vector().size
    y2 = RowDerivatives(np.zeros(n), np.zeros((n, nv)), np.zeros((n, nv)), np.zeros((n, nv)), np.zeros((n, na)),
                        np.zeros(n))
    dy2 = RowDerivatives(np.zeros(n), np.zeros((n, nv)), np.zeros((n, nv)), np.zeros((n, nv)), np.zeros((n, na)),
                         np.zeros(n))
    for k, name in enumerate(names):
        fn, a = gait.function(name), gait.params[name]
        f0, f1, f2 = fn.derivatives(t, a)
        y = output(name)(kin) - apply(tau, f0, f1, f2, float(fn.d3(t, a)))
        G0, G1, _ = fn.parameter_jacobians(t, a)
        y2.values[k], y2.dq[k] = y.value, y.J
        y2.dalpha[k, slices[name]], y2.dp0[k], y2.dalpha[k, 0] = -G0, f1 / V, f1 * t / V
        dy2.values[k], dy2.dq[k], dy2.dv[k] = y.rate, y.rate_q, y.J
        dy2.dalpha[k, slices[name]], dy2.dp0[k] = -G1 * td, f2 * td / V
        dy2.dalpha[k, 0] = (f2 * t * td + f1 * td) / V
    return y2, dy2
