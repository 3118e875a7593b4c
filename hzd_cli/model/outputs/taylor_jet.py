"""Taylor jets: a function of the configuration along a motion, with its state derivatives.

For a scalar y(q) evaluated along a motion with configuration q, velocity v and
acceleration a (each (nv,)), a :class:`TaylorJet` holds

* ``value``   y,
* ``J``       dy/dq (nv,),
* ``rate``    ydot = J v,                 ``rate_q`` = d(ydot)/dq (nv,)  (d(ydot)/dv = J),
* ``acc``     yddot = J a + Jdot v,       ``acc_q`` = d(yddot)/dq (nv,),
                                          ``acc_v`` = d(yddot)/dv (nv,)  (d(yddot)/da = J).

These are the exact first derivatives that a direct-collocation NLP needs for the
virtual constraints y2 = y_a(q) - y_d(tau(q)) and their first two time derivatives
(Ames (16)-(18); Zhao (32)). The drift of :class:`hzd_cli.model.outputs.jet.Jet` is
``acc - J a`` (:meth:`TaylorJet.drift`).

Jets combine by the chain rule: for y = g(x),
    J = g' J_x,  rate = g' r_x,  rate_q = g' r_x,q + g'' r_x J_x,
    acc = g' a_x + g'' r_x^2,
    acc_q = g' a_x,q + g'' a_x J_x + g''' r_x^2 J_x + 2 g'' r_x r_x,q,
    acc_v = g' a_x,v + 2 g'' r_x J_x,
and for functions of several jets the sums of :func:`chain`. Outputs written once with
``+ - * /`` (:mod:`hzd_cli.model.outputs.definitions`) therefore evaluate to Taylor jets on
:class:`hzd_cli.model.robot.motion_kinematics.MotionKinematics`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Union

import numpy as np

from hzd_cli.model.outputs.jet import Quotients

Number = Union[float, np.ndarray]


class TaylorJet(Quotients):
    """y with dy/dq, its first two time derivatives and their state derivatives (module docstring).

    A plain slotted class (created in the inner loop of every NLP evaluation). The four
    (nv,) rows J, rate_q, acc_q, acc_v are held as one array ``rows`` (4, nv), so that an
    operation is a few small matrix products: for y = g(x), rows_y = A(g', h, s) rows_x with
    h = g'' r_x, s = g'' a_x + g''' r_x^2 and

        A(g, h, s) = [[g, 0, 0, 0], [h, g, 0, 0], [s, 2 h, g, 0], [2 h, 0, 0, g]],

    and for several arguments the sum of such products (:func:`chain`). The arrays may be
    shared between jets and are never modified in place.
    """

    __slots__ = ("value", "rate", "acc", "rows")

    #: The jet's quantities, in the constructor's order.
    FIELDS = ("value", "J", "rate", "rate_q", "acc", "acc_q", "acc_v")

    def __init__(self, value: float, J: np.ndarray, rate: float, rate_q: np.ndarray, acc: float,
                 acc_q: np.ndarray, acc_v: np.ndarray) -> None:
        self.value = value
        self.rate = rate
        self.acc = acc
        self.rows = np.stack((J, rate_q, acc_q, acc_v))

    @classmethod
    def of_rows(cls, value: float, rate: float, acc: float, rows: np.ndarray) -> "TaylorJet":
        """A jet from its scalars and its rows (J, rate_q, acc_q, acc_v) stacked as (4, nv)."""
        jet = cls.__new__(cls)
        jet.value, jet.rate, jet.acc, jet.rows = value, rate, acc, rows
        return jet

    @property
    def J(self) -> np.ndarray:
        """dy/dq (nv,)."""
        return self.rows[0]

    @property
    def rate_q(self) -> np.ndarray:
        """d(ydot)/dq (nv,)."""
        return self.rows[1]

    @property
    def acc_q(self) -> np.ndarray:
        """d(yddot)/dq (nv,)."""
        return self.rows[2]

    @property
    def acc_v(self) -> np.ndarray:
        """d(yddot)/dv (nv,)."""
        return self.rows[3]

    def __repr__(self) -> str:
        return f"TaylorJet(value={self.value!r}, rate={self.rate!r}, acc={self.acc!r})"

    @staticmethod
    def constant(value: float, nv: int) -> "TaylorJet":
        """A constant: every derivative zero."""
        return TaylorJet.of_rows(float(value), 0.0, 0.0, np.zeros((4, nv)))

    @staticmethod
    def linear(c: np.ndarray, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> "TaylorJet":
        """y = c . q (c, q, v, a of shape (nv,)): J = c, rate = c . v, acc = c . a."""
        c = np.asarray(c, dtype=float)
        rows = np.zeros((4, c.size))
        rows[0] = c
        return TaylorJet.of_rows(float(c @ q), float(c @ v), float(c @ a), rows)

    def drift(self, a: np.ndarray) -> float:
        """Jdot v = acc - J a, the drift of :class:`hzd_cli.model.outputs.jet.Jet` [unit/s^2]."""
        return float(self.acc - self.J @ a)

    def __add__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            return TaylorJet.of_rows(self.value + float(other), self.rate, self.acc, self.rows)
        return TaylorJet.of_rows(self.value + other.value, self.rate + other.rate, self.acc + other.acc,
                                 self.rows + other.rows)

    __radd__ = __add__

    def __neg__(self) -> "TaylorJet":
        return TaylorJet.of_rows(-self.value, -self.rate, -self.acc, -self.rows)

    def __sub__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            return TaylorJet.of_rows(self.value - float(other), self.rate, self.acc, self.rows)
        return TaylorJet.of_rows(self.value - other.value, self.rate - other.rate, self.acc - other.acc,
                                 self.rows - other.rows)

    def __rsub__(self, other: float) -> "TaylorJet":
        return TaylorJet.of_rows(float(other) - self.value, -self.rate, -self.acc, -self.rows)

    def __mul__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            k = float(other)
            return TaylorJet.of_rows(k * self.value, k * self.rate, k * self.acc, k * self.rows)
        # chain with gradient (w, x), Hessian [[0, 1], [1, 0]]: h = (r_w, r_x), s = (a_w, a_x)
        return _combine((self, other), self.value * other.value, (other.value, self.value),
                        (other.rate, self.rate), (other.acc, self.acc))

    __rmul__ = __mul__

    def reciprocal(self) -> "TaylorJet":
        """1/y, with g' = -1/y^2, g'' = 2/y^3, g''' = -6/y^4."""
        y = self.value
        return apply(self, 1.0 / y, -1.0 / y**2, 2.0 / y**3, -6.0 / y**4)


def _lifted(g: float, h: float, s: float) -> np.ndarray:
    """A(g, h, s) (4, 4) of the class docstring: how an argument's rows enter the result's."""
    return np.array(((g, 0.0, 0.0, 0.0), (h, g, 0.0, 0.0), (s, 2.0 * h, g, 0.0), (2.0 * h, 0.0, 0.0, g)))


def apply(x: TaylorJet, g: float, g1: float, g2: float, g3: float) -> TaylorJet:
    """Chain rule for a scalar function with value g and derivatives g1, g2, g3 at x.value."""
    r = x.rate
    h = g2 * r
    return TaylorJet.of_rows(float(g), g1 * r, g1 * x.acc + h * r, _lifted(g1, h, g2 * x.acc + g3 * r * r) @ x.rows)


def chain(xs: Sequence[TaylorJet], g: float, grad: Sequence[float], hess: Sequence[Sequence[float]],
          third: Sequence[Sequence[Sequence[float]]] | None = None) -> TaylorJet:
    """Multivariate chain rule for y = g(x_1, ..., x_n) with its derivatives at the jets' values.

    Args:
        xs: The argument jets x_i, n of them.
        g: g at the values.
        grad: dg/dx_i, (n,).
        hess: d2g/dx_i dx_j, (n, n), symmetric.
        third: d3g/dx_i dx_j dx_k, (n, n, n), symmetric (None: all zero).

    With h_i = sum_j g_ij r_j, s_i = sum_j g_ij a_j + sum_jk g_ijk r_j r_k:
    J = sum g_i J_i, rate = sum g_i r_i, rate_q = sum g_i r_i,q + h_i J_i,
    acc = sum g_i a_i + h_i r_i, acc_q = sum g_i a_i,q + s_i J_i + 2 h_i r_i,q,
    acc_v = sum g_i a_i,v + 2 h_i J_i; that is rows = sum_i A(g_i, h_i, s_i) rows_i.
    """
    n = len(xs)
    r = [x.rate for x in xs]
    h = [sum(hess[i][j] * r[j] for j in range(n)) for i in range(n)]
    s = [sum(hess[i][j] * xs[j].acc for j in range(n)) for i in range(n)]
    if third is not None:
        s = [s[i] + sum(third[i][j][k] * r[j] * r[k] for j in range(n) for k in range(n)) for i in range(n)]
    return _combine(xs, g, grad, h, s)


def _combine(xs: Sequence[TaylorJet], g: float, grad: Sequence[float], h: Sequence[float],
             s: Sequence[float]) -> TaylorJet:
    """The sums of :func:`chain` from g_i, h_i and s_i."""
    rate = sum(gi * x.rate for gi, x in zip(grad, xs))
    acc = sum(gi * x.acc + hi * x.rate for gi, hi, x in zip(grad, h, xs))
    A = _lifted_pair(grad, h, s) if len(xs) == 2 else np.hstack([_lifted(*c) for c in zip(grad, h, s)])
    return TaylorJet.of_rows(float(g), float(rate), float(acc), A @ np.concatenate([x.rows for x in xs]))


def _lifted_pair(g: Sequence[float], h: Sequence[float], s: Sequence[float]) -> np.ndarray:
    """[A(g_1, h_1, s_1), A(g_2, h_2, s_2)] (4, 8) in one array (products and atan2: the hot path)."""
    (g1, g2), (h1, h2), (s1, s2) = g, h, s
    return np.array(((g1, 0.0, 0.0, 0.0, g2, 0.0, 0.0, 0.0), (h1, g1, 0.0, 0.0, h2, g2, 0.0, 0.0),
                     (s1, 2.0 * h1, g1, 0.0, s2, 2.0 * h2, g2, 0.0), (2.0 * h1, 0.0, 0.0, g1, 2.0 * h2, 0.0, 0.0, g2)))


def sin(x: Union[TaylorJet, Number]) -> Union[TaylorJet, Number]:
    """sin of a number, an array or a jet."""
    if isinstance(x, TaylorJet):
        s, c = np.sin(x.value), np.cos(x.value)
        return apply(x, s, c, -s, -c)
    return np.sin(x)


def cos(x: Union[TaylorJet, Number]) -> Union[TaylorJet, Number]:
    """cos of a number, an array or a jet."""
    if isinstance(x, TaylorJet):
        s, c = np.sin(x.value), np.cos(x.value)
        return apply(x, c, -s, -c, s)
    return np.cos(x)


def atan2(y: Union[TaylorJet, Number], x: Union[TaylorJet, Number]) -> Union[TaylorJet, Number]:
    """atan2(y, x) of numbers, arrays or jets (both jets, or neither).

    atan2(y, x) = Im log(x + i y), so with z = x + i y every partial derivative with k
    differentiations in y and n - k in x is Im(i^k (-1)^(n-1) (n-1)! / z^n).
    """
    if not isinstance(y, TaylorJet):
        return np.arctan2(y, x)
    w = 1.0 / complex(x.value, y.value)
    d1, d2, d3 = w, -w * w, 2.0 * w * w * w     # d^n log z / dz^n
    gyy, gyx, gxx = (-d2).imag, (1j * d2).imag, d2.imag
    gyyy, gyyx, gyxx, gxxx = (-1j * d3).imag, (-d3).imag, (1j * d3).imag, d3.imag
    ry, rx = y.rate, x.rate
    h = (gyy * ry + gyx * rx, gyx * ry + gxx * rx)
    s = (gyy * y.acc + gyx * x.acc + gyyy * ry * ry + 2.0 * gyyx * ry * rx + gyxx * rx * rx,
         gyx * y.acc + gxx * x.acc + gyyx * ry * ry + 2.0 * gyxx * ry * rx + gxxx * rx * rx)
    return _combine((y, x), float(np.arctan2(y.value, x.value)), ((1j * d1).imag, d1.imag), h, s)


def value_of(x: Union[TaylorJet, Number]) -> Number:
    """The plain value of a jet, or the argument itself."""
    return x.value if isinstance(x, TaylorJet) else x
