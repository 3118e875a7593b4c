"""Walking functions: the time courses that describe human outputs.

* linear ``y = v t`` (Ames (9) y_H,1; Jiang (1)), for the velocity-modulating output;
* the canonical walking function (CWF), Ames (9) y_H,2 / Jiang (2):
  ``y = exp(-a4 t) (a1 cos(a2 t) + a3 sin(a2 t)) + a5``, the response of a linear
  mass-spring-damper with constant forcing;
* the extended canonical walking function (ECWF), Zhao (26):
  ``y = exp(-a4 t) (a1 cos(a2 t) + a3 sin(a2 t)) + a5 cos(a6 t) + kappa sin(a6 t) + a7``
  with ``kappa = 2 a4 a5 a6 / (a2^2 + a4^2 + a6^2)``.

Each has analytic first and second time derivatives and a gradient in its parameters.
For direct collocation each also has its third time derivative and the closed-form
parameter Jacobians of y, dy/dt and d2y/dt2 (the virtual constraints y_a(q) - y_d(tau, a)
of Ames (16) / Zhao (32) and their time derivatives, differentiated in a).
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
    def d3(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """d^3y/dt^3 in [unit/s^3]."""

    @abstractmethod
    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        """dy/da, shape (K, n_params) (or (n_params,) for scalar t)."""

    @abstractmethod
    def parameter_jacobians(self, t: ArrayLike, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(dy/da, d(dy/dt)/da, d(d2y/dt2)/da), each (K, n_params) (or (n_params,) for scalar t)."""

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

    def d3(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return np.zeros_like(np.asarray(t, dtype=float))

    def gradient(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return np.asarray(t, dtype=float)[..., None]

    def parameter_jacobians(self, t: ArrayLike, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(t, 1, 0): y = v t, dy/dt = v, d2y/dt2 = 0."""
        t = np.asarray(t, dtype=float)[..., None]
        return t, np.ones_like(t), np.zeros_like(t)

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        return float(a[0]) * t, float(a[0]), 0.0

    @property
    def nonlinear_index(self) -> tuple[int, ...]:
        return ()

    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        return np.asarray(t, dtype=float)[:, None]


#: Largest argument of math.exp that does not overflow a float64 (log of its largest value, 709.78).
_EXP_LIMIT = math.log(np.finfo(float).max)


def _damped_scalar(t: float, a2: float, a4: float, p: float, q: float) -> tuple[float, float, float]:
    """exp(-a4 t)(p cos(a2 t) + q sin(a2 t)) and its first two time derivatives at one t (inf or nan
    where exp(-a4 t) overflows, as numpy gives: a solver's trial point far out is refused, not an error)."""
    exponent = -a4 * t
    e = math.exp(exponent) if exponent < _EXP_LIMIT else math.inf
    c, s = math.cos(a2 * t), math.sin(a2 * t)
    p1, q1 = a2 * q - a4 * p, -a2 * p - a4 * q
    p2, q2 = a2 * q1 - a4 * p1, -a2 * p1 - a4 * q1
    return e * (p * c + q * s), e * (p1 * c + q1 * s), e * (p2 * c + q2 * s)


def _damped(t: np.ndarray, a2: float, a4: float, p: float, q: float, order: int,
            basis: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The order-th time derivative of exp(-a4 t)(p cos(a2 t) + q sin(a2 t)).

    Differentiation maps (p, q) -> (a2 q - a4 p, -a2 p - a4 q), so it stays of the same form.
    ``basis``: :func:`_damped_basis` at (t, a2, a4), when the caller has it.
    """
    for _ in range(order):
        p, q = a2 * q - a4 * p, -a2 * p - a4 * q
    e, c, s = basis if basis is not None else _damped_basis(t, a2, a4)
    return e * (p * c + q * s)


def _damped_basis(t: np.ndarray, a2: float, a4: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """exp(-a4 t), cos(a2 t), sin(a2 t): what every derivative of the damped term is made of."""
    return np.exp(-a4 * t), np.cos(a2 * t), np.sin(a2 * t)


def _damped_coefficients(a2: float, a4: float, p: float, q: float, order: int) -> tuple[float, float]:
    """(p, q) of the order-th time derivative of exp(-a4 t)(p cos(a2 t) + q sin(a2 t))."""
    for _ in range(order):
        p, q = a2 * q - a4 * p, -a2 * p - a4 * q
    return p, q


def _damped_parameter_jacobian(t: np.ndarray, a: np.ndarray, order: int,
                               basis: tuple[np.ndarray, np.ndarray, np.ndarray]) -> list[np.ndarray]:
    """d/d(a1, a2, a3, a4) of D_n, the order-th time derivative of exp(-a4 t)(a1 cos(a2 t) + a3 sin(a2 t)).

    Differentiation multiplies (p, q) by T = -a4 I + a2 K with K (p, q) = (q, -p); I and K
    commute, so dT^n/da2 = n T^(n-1) K and dT^n/da4 = -n T^(n-1), and with c = cos(a2 t),
    s = sin(a2 t), (p_n, q_n) = T^n (a1, a3):
    dD_n/da1 = D_n(1, 0), dD_n/da3 = D_n(0, 1),
    dD_n/da2 = n D_(n-1)(a3, -a1) + t exp(-a4 t)(q_n c - p_n s), dD_n/da4 = -t D_n - n D_(n-1)(a1, a3).
    ``basis``: :func:`_damped_basis` at (t, a2, a4).
    """
    a1, a2, a3, a4, b = a[0], a[1], a[2], a[3], basis
    p_n, q_n = _damped_coefficients(a2, a4, a1, a3, order)
    d_a2 = t * _damped(t, a2, a4, q_n, -p_n, 0, b)
    d_a4 = -t * _damped(t, a2, a4, a1, a3, order, b)
    if order > 0:
        d_a2 = d_a2 + order * _damped(t, a2, a4, a3, -a1, order - 1, b)
        d_a4 = d_a4 - order * _damped(t, a2, a4, a1, a3, order - 1, b)
    return [_damped(t, a2, a4, 1.0, 0.0, order, b), d_a2, _damped(t, a2, a4, 0.0, 1.0, order, b), d_a4]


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

    def d3(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        return _damped(np.asarray(t, dtype=float), a[1], a[3], a[0], a[2], 3)

    def derivatives(self, t: float, a: np.ndarray) -> tuple[float, float, float]:
        y, d1, d2 = _damped_scalar(t, a[1], a[3], a[0], a[2])
        return y + a[4], d1, d2

    def parameter_jacobians(self, t: ArrayLike, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closed form of :func:`_damped_parameter_jacobian`; the constant a5 enters y only."""
        t = np.asarray(t, dtype=float)
        basis = _damped_basis(t, a[1], a[3])
        return tuple(np.stack(_damped_parameter_jacobian(t, a, n, basis) + [np.full_like(t, 1.0 if n == 0 else 0.0)],
                              axis=-1) for n in range(3))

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

    def d3(self, t: ArrayLike, a: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        kappa = a[4] * self.kappa_factor(a[1], a[3], a[5])
        return _damped(t, a[1], a[3], a[0], a[2], 3) + _forced_partials(t, a[4], kappa, a[5], 3)[0]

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

    def kappa_gradient(self, a: np.ndarray) -> tuple[float, float, float, float]:
        """d kappa / d(a2, a4, a5, a6) of kappa = 2 a4 a5 a6 / (a2^2 + a4^2 + a6^2), Zhao (26)."""
        a2, a4, a5, a6 = a[1], a[3], a[4], a[5]
        den = a2 * a2 + a4 * a4 + a6 * a6
        kappa = a5 * self.kappa_factor(a2, a4, a6)
        return (-2.0 * a2 * kappa / den, 2.0 * a5 * a6 / den - 2.0 * a4 * kappa / den,
                self.kappa_factor(a2, a4, a6), 2.0 * a4 * a5 / den - 2.0 * a6 * kappa / den)

    def parameter_jacobians(self, t: ArrayLike, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The CWF part's closed form plus the forced response's, with kappa's dependence on a2, a4, a5, a6."""
        t = np.asarray(t, dtype=float)
        kappa = a[4] * self.kappa_factor(a[1], a[3], a[5])
        k2, k4, k5, k6 = self.kappa_gradient(a)
        basis, wave = _damped_basis(t, a[1], a[3]), np.exp(1j * a[5] * t)
        result = []
        for n in range(3):
            d1, d2, d3, d4 = _damped_parameter_jacobian(t, a, n, basis)
            _, f_a5, f_kappa, f_w = _forced_partials(t, a[4], kappa, a[5], n, wave)
            result.append(np.stack([d1, d2 + f_kappa * k2, d3, d4 + f_kappa * k4, f_a5 + f_kappa * k5,
                                    f_w + f_kappa * k6, np.full_like(t, 1.0 if n == 0 else 0.0)], axis=-1))
        return tuple(result)

    @property
    def nonlinear_index(self) -> tuple[int, ...]:
        return (1, 3, 5)

    def linear_basis(self, t: np.ndarray, nonlinear: np.ndarray) -> np.ndarray:
        a2, a4, a6 = nonlinear
        e = np.exp(-a4 * t)
        forced = np.cos(a6 * t) + self.kappa_factor(a2, a4, a6) * np.sin(a6 * t)
        return np.stack([e * np.cos(a2 * t), e * np.sin(a2 * t), forced, np.ones_like(e)], axis=-1)


def _forced_partials(t: np.ndarray, a5: float, kappa: float, w: float, order: int,
                     wave: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """F_n, the order-th time derivative of a5 cos(w t) + kappa sin(w t), and dF_n/da5, dF_n/dkappa,
    dF_n/dw at fixed kappa.

    F_n = Re((a5 - i kappa) (i w)^n exp(i w t)), so dF_n/da5 = Re((i w)^n e), dF_n/dkappa =
    Re(-i (i w)^n e) and dF_n/dw = Re((a5 - i kappa) (n i^n w^(n-1) + i t (i w)^n) e), e = exp(i w t)
    (``wave``, when the caller has it).
    """
    e = np.exp(1j * w * t) if wave is None else wave
    power = (1j * w) ** order
    dpower = order * 1j ** order * w ** (order - 1) if order > 0 else 0.0
    amplitude = a5 - 1j * kappa
    return ((amplitude * power * e).real, (power * e).real, (-1j * power * e).real,
            (amplitude * (dpower + 1j * t * power) * e).real)


#: Walking functions by config name.
WALKING_FUNCTIONS: dict[str, WalkingFunction] = {f.name: f for f in (Linear(), CWF(), ECWF())}


def walking_function(name: str) -> WalkingFunction:
    """Look up a walking function by name (``linear``, ``cwf``, ``ecwf``)."""
    return WALKING_FUNCTIONS[name]
