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
(Ames (16)-(18); Zhao (32)). The drift of :class:`hzd_cli.model.jet.Jet` is
``acc - J a`` (:meth:`TaylorJet.drift`).

Jets combine by the chain rule: for y = g(x),
    J = g' J_x,  rate = g' r_x,  rate_q = g' r_x,q + g'' r_x J_x,
    acc = g' a_x + g'' r_x^2,
    acc_q = g' a_x,q + g'' a_x J_x + g''' r_x^2 J_x + 2 g'' r_x r_x,q,
    acc_v = g' a_x,v + 2 g'' r_x J_x,
and for functions of several jets the sums of :func:`chain`. Outputs written once with
``+ - * /`` (:mod:`hzd_cli.model.outputs`) therefore evaluate to Taylor jets on
:class:`hzd_cli.model.motion_kinematics.MotionKinematics`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Union

import numpy as np

Number = Union[float, np.ndarray]


class TaylorJet:
    """y with dy/dq, its first two time derivatives and their state derivatives (module docstring).

    A plain slotted class (created in the inner loop of every NLP evaluation); the arrays
    may be shared between jets and are never modified in place.
    """

    __slots__ = ("value", "J", "rate", "rate_q", "acc", "acc_q", "acc_v")

    def __init__(self, value: float, J: np.ndarray, rate: float, rate_q: np.ndarray, acc: float,
                 acc_q: np.ndarray, acc_v: np.ndarray) -> None:
        self.value = value
        self.J = J
        self.rate = rate
        self.rate_q = rate_q
        self.acc = acc
        self.acc_q = acc_q
        self.acc_v = acc_v

    def __repr__(self) -> str:
        return f"TaylorJet(value={self.value!r}, rate={self.rate!r}, acc={self.acc!r})"

    @staticmethod
    def constant(value: float, nv: int) -> "TaylorJet":
        """A constant: every derivative zero."""
        zero = np.zeros(nv)
        return TaylorJet(float(value), zero, 0.0, zero, 0.0, zero, zero)

    @staticmethod
    def linear(c: np.ndarray, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> "TaylorJet":
        """y = c . q (c, q, v, a of shape (nv,)): J = c, rate = c . v, acc = c . a."""
        c = np.asarray(c, dtype=float)
        zero = np.zeros(c.size)
        return TaylorJet(float(c @ q), c, float(c @ v), zero, float(c @ a), zero, zero)

    def drift(self, a: np.ndarray) -> float:
        """Jdot v = acc - J a, the drift of :class:`hzd_cli.model.jet.Jet` [unit/s^2]."""
        return float(self.acc - self.J @ a)

    def _lift(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        return other if isinstance(other, TaylorJet) else TaylorJet.constant(other, self.J.size)

    def __add__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            return TaylorJet(self.value + float(other), self.J, self.rate, self.rate_q, self.acc, self.acc_q,
                             self.acc_v)
        return TaylorJet(self.value + other.value, self.J + other.J, self.rate + other.rate,
                         self.rate_q + other.rate_q, self.acc + other.acc, self.acc_q + other.acc_q,
                         self.acc_v + other.acc_v)

    __radd__ = __add__

    def __neg__(self) -> "TaylorJet":
        return TaylorJet(-self.value, -self.J, -self.rate, -self.rate_q, -self.acc, -self.acc_q, -self.acc_v)

    def __sub__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            return self + (-float(other))
        return self + (-other)

    def __rsub__(self, other: float) -> "TaylorJet":
        return (-self) + float(other)

    def __mul__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            k = float(other)
            return TaylorJet(k * self.value, k * self.J, k * self.rate, k * self.rate_q, k * self.acc,
                             k * self.acc_q, k * self.acc_v)
        return _product(self, other)

    __rmul__ = __mul__

    def __truediv__(self, other: Union["TaylorJet", float]) -> "TaylorJet":
        if not isinstance(other, TaylorJet):
            return self * (1.0 / float(other))
        return self * other.reciprocal()

    def __rtruediv__(self, other: float) -> "TaylorJet":
        return self.reciprocal() * float(other)

    def reciprocal(self) -> "TaylorJet":
        """1/y, with g' = -1/y^2, g'' = 2/y^3, g''' = -6/y^4."""
        y = self.value
        return apply(self, 1.0 / y, -1.0 / y**2, 2.0 / y**3, -6.0 / y**4)


def _product(x: TaylorJet, w: TaylorJet) -> TaylorJet:
    """x w: :func:`chain` with gradient (w, x), Hessian [[0, 1], [1, 0]], no third derivatives."""
    return TaylorJet(x.value * w.value,
                     w.value * x.J + x.value * w.J,
                     w.value * x.rate + x.value * w.rate,
                     w.value * x.rate_q + x.value * w.rate_q + w.rate * x.J + x.rate * w.J,
                     w.value * x.acc + x.value * w.acc + 2.0 * x.rate * w.rate,
                     w.value * x.acc_q + x.value * w.acc_q + w.acc * x.J + x.acc * w.J
                     + 2.0 * (w.rate * x.rate_q + x.rate * w.rate_q),
                     w.value * x.acc_v + x.value * w.acc_v + 2.0 * (w.rate * x.J + x.rate * w.J))


def apply(x: TaylorJet, g: float, g1: float, g2: float, g3: float) -> TaylorJet:
    """Chain rule for a scalar function with value g and derivatives g1, g2, g3 at x.value."""
    r = x.rate
    return TaylorJet(float(g), g1 * x.J, g1 * r, g1 * x.rate_q + (g2 * r) * x.J,
                     g1 * x.acc + g2 * r * r,
                     g1 * x.acc_q + (g2 * x.acc + g3 * r * r) * x.J + (2.0 * g2 * r) * x.rate_q,
                     g1 * x.acc_v + (2.0 * g2 * r) * x.J)


def chain(xs: Sequence[TaylorJet], g: float, grad: Sequence[float], hess: Sequence[Sequence[float]],
          third: Sequence[Sequence[Sequence[float]]]) -> TaylorJet:
    """Multivariate chain rule for y = g(x_1, ..., x_n) with its derivatives at the jets' values.

    Args:
        xs: The argument jets x_i, n of them.
        g: g at the values.
        grad: dg/dx_i, (n,).
        hess: d2g/dx_i dx_j, (n, n), symmetric.
        third: d3g/dx_i dx_j dx_k, (n, n, n), symmetric.

    With h_i = sum_j g_ij r_j, s_i = sum_j g_ij a_j + sum_jk g_ijk r_j r_k:
    J = sum g_i J_i, rate = sum g_i r_i, rate_q = sum g_i r_i,q + h_i J_i,
    acc = sum g_i a_i + h_i r_i, acc_q = sum g_i a_i,q + s_i J_i + 2 h_i r_i,q,
    acc_v = sum g_i a_i,v + 2 h_i J_i.
    """
    n = len(xs)
    r = [x.rate for x in xs]
    h = [sum(hess[i][j] * r[j] for j in range(n)) for i in range(n)]
    s = [sum(hess[i][j] * xs[j].acc + sum(third[i][j][k] * r[j] * r[k] for k in range(n)) for j in range(n))
         for i in range(n)]
    J = sum(grad[i] * xs[i].J for i in range(n))
    rate_q = sum(grad[i] * xs[i].rate_q + h[i] * xs[i].J for i in range(n))
    acc_q = sum(grad[i] * xs[i].acc_q + s[i] * xs[i].J + 2.0 * h[i] * xs[i].rate_q for i in range(n))
    acc_v = sum(grad[i] * xs[i].acc_v + 2.0 * h[i] * xs[i].J for i in range(n))
    return TaylorJet(float(g), J, float(sum(grad[i] * r[i] for i in range(n))), rate_q,
                     float(sum(grad[i] * xs[i].acc + h[i] * r[i] for i in range(n))), acc_q, acc_v)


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
    grad = [(1j * d1).imag, d1.imag]             # (d/dy, d/dx)
    hess = [[(-d2).imag, (1j * d2).imag], [(1j * d2).imag, d2.imag]]
    third = [[[(-1j * d3).imag, (-d3).imag], [(-d3).imag, (1j * d3).imag]],
             [[(-d3).imag, (1j * d3).imag], [(1j * d3).imag, d3.imag]]]
    return chain((y, x), float(np.arctan2(y.value, x.value)), grad, hess, third)


def value_of(x: Union[TaylorJet, Number]) -> Number:
    """The plain value of a jet, or the argument itself."""
    return x.value if isinstance(x, TaylorJet) else x
