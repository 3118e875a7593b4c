"""Walking functions: the time courses that describe human outputs.

* linear ``y = v t`` (Ames (9) y_H,1; Jiang (1)), for the velocity-modulating output;
* the canonical walking function (CWF), Ames (9) y_H,2 / Jiang (2):
  ``y = exp(-a4 t) (a1 cos(a2 t) + a3 sin(a2 t)) + a5``, the response of a linear
  mass-spring-damper with constant forcing;
* the extended canonical walking function (ECWF), Zhao (26):
  ``y = exp(-a4 t) (a1 cos(a2 t) + a3 sin(a2 t)) + a5 cos(a6 t) + kappa sin(a6 t) + a7``
  with ``kappa = 2 a4 a5 a6 / (a2^2 + a4^2 + a6^2)``.

Each has analytic first and second time derivatives and a gradient in its parameters.
Times ``t`` are in [s] (scalar or array, shape (K,)); parameters ``a`` have shape (n,).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np
from numpy.typing import ArrayLike


class WalkingFunction(ABC):
    """A parametrized function of time y(t, a) with analytic derivatives.

    Attributes:
        name: Key used in configs and artifacts (``linear``, ``cwf``, ``ecwf``).
        param_names: Names of the parameters, in order (``v`` or ``a1``..``an``).
        n_linear: The parameters are split as (nonlinear, linear): for fixed nonlinear
            parameters y is linear in the rest, which the fit exploits (variable projection).
    """

    name: str
    param_names: tuple[str, ...]

    @property
    def n_params(self) -> int:
        return len(self.param_names)

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        """(y, dy/dt, d2y/dt2) at one time t [s] (scalar fast path for controllers)."""
        return float(self.value(t, a)), float(self.d1(t, a)), float(self.d2(t, a))

    @abstractmethod
    def value(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """y(t, a)."""

    @abstractmethod
    def d1(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """dy/dt in [unit/s]."""

    @abstractmethod
    def d2(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """d^2y/dt^2 in [unit/s^2]."""

    @abstractmethod
    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """dy/da, shape (K, n_params) (or (n_params,) for scalar t)."""

    @property
    @abstractmethod
    def nonlinear_index(self) -> tuple[int, ...]:
        """Indices of the parameters in which y is nonlinear."""

    @abstractmethod
    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        """Basis B (K, n_linear) with y = B @ a[linear] for the given nonlinear parameters.

        ``nonlinear`` may also hold arrays of shape (P, 1) per parameter, giving B of
        shape (P, K, n_linear) for P parameter points at once.
        """

    def assemble(self, nonlinear: np.ndarray, linear: np.ndarray) -> np.ndarray:
        """Full parameter vector from its nonlinear and linear parts."""
        a = np.empty(self.n_params)
        nl = list(self.nonlinear_index)
        lin = [i for i in range(self.n_params) if i not in nl]
        a[nl] = nonlinear
        a[lin] = linear
        return a


class Linear(WalkingFunction):
    """y = v t (Ames (9), first line): hip position at constant speed v [m/s]."""

    name = "linear"
    param_names = ("v",)

    def value(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return a[0] * np.asarray(t, dtype=float)

    def d1(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return np.full_like(np.asarray(t, dtype=float), a[0])

    def d2(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return np.zeros_like(np.asarray(t, dtype=float))

    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return np.asarray(t, dtype=float)[..., None]

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        return float(a[0]) * t, float(a[0]), 0.0

    @property
    def nonlinear_index(self) -> tuple[int, ...]:
        return ()

    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        return np.asarray(t, dtype=float)[:, None]


def _damped_scalar(t: float, a2: float, a4: float, p: float, q: float) -> tuple[float, float, float]:
    """exp(-a4 t)(p cos(a2 t) + q sin(a2 t)) and its first two time derivatives at one t."""
    e, c, s = math.exp(-a4 * t), math.cos(a2 * t), math.sin(a2 * t)
    p1, q1 = a2 * q - a4 * p, -a2 * p - a4 * q
    p2, q2 = a2 * q1 - a4 * p1, -a2 * p1 - a4 * q1
    return e * (p * c + q * s), e * (p1 * c + q1 * s), e * (p2 * c + q2 * s)


def _damped(t: np.ndarray, a2: float, a4: float, p: float, q: float, order: int) -> np.ndarray:
    """The order-th time derivative of exp(-a4 t)(p cos(a2 t) + q sin(a2 t)).

    Differentiation maps (p, q) -> (a2 q - a4 p, -a2 p - a4 q), so it stays of the same form.
    """
    for _ in range(order):
        p, q = a2 * q - a4 * p, -a2 * p - a4 * q
    return np.exp(-a4 * t) * (p * np.cos(a2 * t) + q * np.sin(a2 * t))


class CWF(WalkingFunction):
    """Canonical walking function, Ames (9) / Jiang (2): a1 = c0, a2 = omega_d,
    a3 = c1, a4 = zeta omega_n, a5 = constant forcing (Jiang (3))."""

    name = "cwf"
    param_names = ("a1", "a2", "a3", "a4", "a5")

    def value(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return _damped(t, a[1], a[3], a[0], a[2], 0) + a[4]

    def d1(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return _damped(np.asarray(t, dtype=float), a[1], a[3], a[0], a[2], 1)

    def d2(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return _damped(np.asarray(t, dtype=float), a[1], a[3], a[0], a[2], 2)

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        y, d1, d2 = _damped_scalar(t, a[1], a[3], a[0], a[2])
        return y + a[4], d1, d2

    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        e, c, s = np.exp(-a[3] * t), np.cos(a[1] * t), np.sin(a[1] * t)
        return np.stack([e * c,
                         e * t * (a[2] * c - a[0] * s),
                         e * s,
                         -t * e * (a[0] * c + a[2] * s),
                         np.ones_like(t)], axis=-1)

    @property
    def nonlinear_index(self) -> tuple[int, ...]:
        return (1, 3)

    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        a2, a4 = nonlinear
        e = np.exp(-a4 * t)
        return np.stack([e * np.cos(a2 * t), e * np.sin(a2 * t), np.ones_like(e)], axis=-1)


class ECWF(WalkingFunction):
    """Extended canonical walking function, Zhao (26): a CWF plus the steady response
    a5 cos(a6 t) + kappa sin(a6 t) to a sinusoidal excitation, plus the constant a7."""

    name = "ecwf"
    param_names = ("a1", "a2", "a3", "a4", "a5", "a6", "a7")

    @staticmethod
    def kappa_factor(a2: float, a4: float, a6: float) -> float:
        """k with kappa = k a5, Zhao (26): k = 2 a4 a6 / (a2^2 + a4^2 + a6^2)."""
        return 2.0 * a4 * a6 / (a2 * a2 + a4 * a4 + a6 * a6)

    def _forced(self, t: np.ndarray, a: np.ndarray, order: int) -> np.ndarray:
        kappa = a[4] * self.kappa_factor(a[1], a[3], a[5])
        w = a[5]
        c, s = np.cos(w * t), np.sin(w * t)
        if order == 0:
            return a[4] * c + kappa * s
        if order == 1:
            return w * (-a[4] * s + kappa * c)
        return -w * w * (a[4] * c + kappa * s)

    def value(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return _damped(t, a[1], a[3], a[0], a[2], 0) + self._forced(t, a, 0) + a[6]

    def d1(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return _damped(t, a[1], a[3], a[0], a[2], 1) + self._forced(t, a, 1)

    def d2(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return _damped(t, a[1], a[3], a[0], a[2], 2) + self._forced(t, a, 2)

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        y, d1, d2 = _damped_scalar(t, a[1], a[3], a[0], a[2])
        kappa = a[4] * self.kappa_factor(a[1], a[3], a[5])
        c, s = math.cos(a[5] * t), math.sin(a[5] * t)
        w = a[5]
        forced = a[4] * c + kappa * s
        return y + forced + a[6], d1 + w * (-a[4] * s + kappa * c), d2 - w * w * forced

    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        a1, a2, a3, a4, a5, a6, _ = a
        g = CWF().gradient(t, a[:5])  # columns for a1..a4 (a5 column replaced below)
        den = a2 * a2 + a4 * a4 + a6 * a6
        kappa = a5 * self.kappa_factor(a2, a4, a6)
        s6, c6 = np.sin(a6 * t), np.cos(a6 * t)
        dk = {1: -2.0 * a2 * kappa / den,
              3: 2.0 * a5 * a6 / den - 2.0 * a4 * kappa / den,
              5: 2.0 * a4 * a5 / den - 2.0 * a6 * kappa / den}
        cols = [g[..., 0], g[..., 1] + dk[1] * s6, g[..., 2], g[..., 3] + dk[3] * s6,
                c6 + self.kappa_factor(a2, a4, a6) * s6,
                -a5 * t * s6 + kappa * t * c6 + dk[5] * s6,
                np.ones_like(t)]
        return np.stack(cols, axis=-1)

    @property
    def nonlinear_index(self) -> tuple[int, ...]:
        return (1, 3, 5)

    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        a2, a4, a6 = nonlinear
        e = np.exp(-a4 * t)
        forced = np.cos(a6 * t) + self.kappa_factor(a2, a4, a6) * np.sin(a6 * t)
        return np.stack([e * np.cos(a2 * t), e * np.sin(a2 * t), forced, np.ones_like(e)], axis=-1)


#: Walking functions by config name.
WALKING_FUNCTIONS: dict[str, WalkingFunction] = {f.name: f for f in (Linear(), CWF(), ECWF())}


def walking_function(name: str) -> WalkingFunction:
    """Look up a walking function by name (``linear``, ``cwf``, ``ecwf``)."""
    return WALKING_FUNCTIONS[name]
