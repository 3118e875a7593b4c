"""Hessian jets: a function of the configuration with its gradient and Hessian.

For y(q) a :class:`HessianJet` holds ``value`` y, ``J`` = dy/dq (nv,) and ``H`` = d2y/dq2
(nv, nv), combined by the second-order chain rule: for y = g(x_1, ..., x_n),
    J = sum_i g_i J_i,   H = sum_i g_i H_i + sum_ij g_ij J_i J_j^T.
The least-norm input of an over-actuated domain (Zhao (32) with a pseudo-inverse) is a
stationarity condition in which the outputs' Jacobians appear, J_y^T w; its exact
q-derivative sum_r w_r H_r needs these Hessians. Outputs written once
(:mod:`hzd_cli.model.outputs.definitions`) evaluate to Hessian jets on
:class:`hzd_cli.model.robot.hessian_kinematics.HessianKinematics`.
"""

from __future__ import annotations

from typing import Union

import numpy as np

Number = Union[float, np.ndarray]


class HessianJet:
    """y, dy/dq (nv,) and d2y/dq2 (nv, nv) (module docstring)."""

    __slots__ = ("value", "J", "H")

    def __init__(self, value: float, J: np.ndarray, H: np.ndarray) -> None:
        self.value, self.J, self.H = value, J, H

    def __repr__(self) -> str:
        return f"HessianJet(value={self.value!r})"

    @staticmethod
    def constant(value: float, nv: int) -> "HessianJet":
        return HessianJet(float(value), np.zeros(nv), np.zeros((nv, nv)))

    def __add__(self, other: Union["HessianJet", float]) -> "HessianJet":
        if not isinstance(other, HessianJet):
            return HessianJet(self.value + float(other), self.J, self.H)
        return HessianJet(self.value + other.value, self.J + other.J, self.H + other.H)

    __radd__ = __add__

    def __neg__(self) -> "HessianJet":
        return HessianJet(-self.value, -self.J, -self.H)

    def __sub__(self, other: Union["HessianJet", float]) -> "HessianJet":
        return self + (-other)

    def __rsub__(self, other: float) -> "HessianJet":
        return (-self) + float(other)

    def __mul__(self, other: Union["HessianJet", float]) -> "HessianJet":
        if not isinstance(other, HessianJet):
            k = float(other)
            return HessianJet(k * self.value, k * self.J, k * self.H)
        cross = np.outer(self.J, other.J)
        return HessianJet(self.value * other.value, other.value * self.J + self.value * other.J,
                          other.value * self.H + self.value * other.H + cross + cross.T)

    __rmul__ = __mul__

    def __truediv__(self, other: Union["HessianJet", float]) -> "HessianJet":
        if not isinstance(other, HessianJet):
            return self * (1.0 / float(other))
        return self * other.reciprocal()

    def __rtruediv__(self, other: float) -> "HessianJet":
        return self.reciprocal() * float(other)

    def reciprocal(self) -> "HessianJet":
        y = self.value
        return apply(self, 1.0 / y, -1.0 / y**2, 2.0 / y**3)


def apply(x: HessianJet, g: float, g1: float, g2: float) -> HessianJet:
    """Chain rule for a scalar function with value g and derivatives g1, g2 at x.value."""
    return HessianJet(float(g), g1 * x.J, g1 * x.H + g2 * np.outer(x.J, x.J))


def atan2(y: Union[HessianJet, Number], x: Union[HessianJet, Number]) -> Union[HessianJet, Number]:
    """atan2(y, x) of numbers, arrays or jets (both jets, or neither).

    d/dy = x/r^2, d/dx = -y/r^2, d2/dy2 = -2xy/r^4, d2/dx2 = 2xy/r^4, d2/dxdy = (y^2 - x^2)/r^4.
    """
    if not isinstance(y, HessianJet):
        return np.arctan2(y, x)
    r2 = y.value ** 2 + x.value ** 2
    gy, gx = x.value / r2, -y.value / r2
    gyy, gxx, gxy = -2 * x.value * y.value / r2**2, 2 * x.value * y.value / r2**2, (y.value**2 - x.value**2) / r2**2
    cross = gxy * np.outer(y.J, x.J)
    H = gy * y.H + gx * x.H + gyy * np.outer(y.J, y.J) + gxx * np.outer(x.J, x.J) + cross + cross.T
    return HessianJet(float(np.arctan2(y.value, x.value)), gy * y.J + gx * x.J, H)
