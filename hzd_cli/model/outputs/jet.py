"""Second-order jets: a function of the state with the derivatives a controller needs.

For a function y(q) evaluated along a motion (q(t), v(t)) a :class:`Jet` holds

* ``value``  y,
* ``J``      dy/dq as a row of length nv (so that ydot = J v),
* ``rate``   ydot = J v,
* ``drift``  the part of yddot not multiplied by vdot: yddot = J vdot + drift.

These are exactly the Lie derivatives of Ames (17)-(18) once vdot is affine in the
input. Jets combine by the chain rule, so an output written once with ``+ - * /``,
:func:`sin`, :func:`cos` works both on plain numbers or arrays (the human data) and on
jets built from Pinocchio kinematics (the robot).
"""

from __future__ import annotations

from typing import Any, Union

import numpy as np

Number = Union[float, np.ndarray]


class Quotients:
    """x / y = x (1/y) for a jet class with ``*`` and ``reciprocal()``: :class:`Jet` and
    :class:`~hzd_cli.model.outputs.taylor_jet.TaylorJet` share the quotient rule."""

    __slots__ = ()

    def __truediv__(self, other: Any) -> Any:
        if not isinstance(other, type(self)):
            return self * (1.0 / float(other))
        return self * other.reciprocal()

    def __rtruediv__(self, other: float) -> Any:
        return self.reciprocal() * float(other)


class Jet(Quotients):
    """y, dy/dq (nv,), ydot and the drift of yddot; see the module docstring.

    A plain slotted class: jets are created in the inner loop of every simulation.
    """

    __slots__ = ("value", "J", "rate", "drift")

    def __init__(self, value: float, J: np.ndarray, rate: float, drift: float) -> None:
        self.value = value
        self.J = J
        self.rate = rate
        self.drift = drift

    def __repr__(self) -> str:
        return f"Jet(value={self.value!r}, rate={self.rate!r}, drift={self.drift!r})"

    @staticmethod
    def constant(value: float, nv: int) -> "Jet":
        return Jet(float(value), np.zeros(nv), 0.0, 0.0)

    def _lift(self, other: Union["Jet", float]) -> "Jet":
        return other if isinstance(other, Jet) else Jet.constant(other, self.J.size)

    def __add__(self, other: Union["Jet", float]) -> "Jet":
        if not isinstance(other, Jet):
            return Jet(self.value + other, self.J, self.rate, self.drift)
        return Jet(self.value + other.value, self.J + other.J, self.rate + other.rate, self.drift + other.drift)

    __radd__ = __add__

    def __neg__(self) -> "Jet":
        return Jet(-self.value, -self.J, -self.rate, -self.drift)

    def __sub__(self, other: Union["Jet", float]) -> "Jet":
        if not isinstance(other, Jet):
            return Jet(self.value - other, self.J, self.rate, self.drift)
        return Jet(self.value - other.value, self.J - other.J, self.rate - other.rate, self.drift - other.drift)

    def __rsub__(self, other: float) -> "Jet":
        return self._lift(other) - self

    def __mul__(self, other: Union["Jet", float]) -> "Jet":
        if not isinstance(other, Jet):
            k = float(other)
            return Jet(k * self.value, k * self.J, k * self.rate, k * self.drift)
        a, b = self, other
        return Jet(a.value * b.value, b.value * a.J + a.value * b.J,
                   a.rate * b.value + a.value * b.rate,
                   a.drift * b.value + a.value * b.drift + 2.0 * a.rate * b.rate)

    __rmul__ = __mul__

    def reciprocal(self) -> "Jet":
        """1/y: d(1/y) = -dy/y^2, second derivative 2 ydot^2 / y^3."""
        return apply(self, 1.0 / self.value, -1.0 / self.value**2, 2.0 / self.value**3)


def apply(x: Jet, g: float, dg: float, ddg: float) -> Jet:
    """Chain rule for a scalar function with value g, slope dg and curvature ddg at x."""
    return Jet(g, dg * x.J, dg * x.rate, dg * x.drift + ddg * x.rate * x.rate)


def sin(x: Union[Jet, Number]) -> Union[Jet, Number]:
    """sin of a number, an array or a jet."""
    if isinstance(x, Jet):
        s, c = np.sin(x.value), np.cos(x.value)
        return apply(x, s, c, -s)
    return np.sin(x)


def cos(x: Union[Jet, Number]) -> Union[Jet, Number]:
    """cos of a number, an array or a jet."""
    if isinstance(x, Jet):
        s, c = np.sin(x.value), np.cos(x.value)
        return apply(x, c, -s, -c)
    return np.cos(x)


def value_of(x: Union[Jet, Number]) -> Number:
    """The plain value of a jet, or the argument itself."""
    return x.value if isinstance(x, Jet) else x


def atan2(y: Union[Jet, Number], x: Union[Jet, Number]) -> Union[Jet, Number]:
    """atan2(y, x) of numbers, arrays or jets (both jets, or neither).

    Partial derivatives: d/dy = x/r^2, d/dx = -y/r^2; second ones d2/dy2 = -2xy/r^4,
    d2/dx2 = 2xy/r^4, d2/dxdy = (y^2 - x^2)/r^4 with r^2 = x^2 + y^2.
    """
    if not isinstance(y, Jet):
        return np.arctan2(y, x)
    r2 = y.value ** 2 + x.value ** 2
    gy, gx = x.value / r2, -y.value / r2
    gyy, gxx, gxy = -2 * x.value * y.value / r2**2, 2 * x.value * y.value / r2**2, (y.value**2 - x.value**2) / r2**2
    return Jet(float(np.arctan2(y.value, x.value)), gy * y.J + gx * x.J, gy * y.rate + gx * x.rate,
               gy * y.drift + gx * x.drift + gyy * y.rate**2 + 2 * gxy * x.rate * y.rate + gxx * x.rate**2)
