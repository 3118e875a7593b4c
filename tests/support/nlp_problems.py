"""Small and large test problems in the SparseNLP form (tests/test_nlp_solver.py, bench/bench_nlp_solver.py)."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

INF = np.inf


class HS071:
    """Hock-Schittkowski problem 71: min x0 x3 (x0 + x1 + x2) + x2 s.t. x0 x1 x2 x3 >= 25,
    |x|^2 = 40, 1 <= x <= 5, from (1, 5, 5, 1); optimum 17.0140173 at (1, 4.743, 3.821, 1.379)."""

    n, m = 4, 2

    def __init__(self) -> None:
        self.x0 = np.array([1.0, 5.0, 5.0, 1.0])
        self.lbx, self.ubx = np.ones(4), np.full(4, 5.0)
        self.lbg, self.ubg = np.array([25.0, 40.0]), np.array([INF, 40.0])

    def objective(self, x: np.ndarray) -> float:
        return float(x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2])

    def gradient(self, x: np.ndarray) -> np.ndarray:
        s = x[0] + x[1] + x[2]
        return np.array([x[3] * s + x[0] * x[3], x[0] * x[3], x[0] * x[3] + 1.0, x[0] * s])

    def constraints(self, x: np.ndarray) -> np.ndarray:
        return np.array([np.prod(x), x @ x])

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        return np.repeat([0, 1], 4), np.tile(np.arange(4), 2)

    def jacobian_values(self, x: np.ndarray) -> np.ndarray:
        products = np.array([x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2]])
        return np.concatenate([products, 2.0 * x])


class HangingChain:
    """A chain of ``links`` rigid links of equal length between (0, 0) and (span, 0), hanging under
    unit weights at its nodes: the discrete catenary.

    Variables: the interior nodes interleaved, (x1, y1, x2, y2, ...), n = 2 (links - 1), with
    0 <= x <= span. Rows: one per link, (|p_k+1 - p_k|^2 - h^2) / (2 h) = 0 (a length, so that a
    violation reads in metres), m = links. Objective: the potential energy per node, mean(y).
    As the links get shorter the solution tends to :meth:`catenary`.
    """

    def __init__(self, links: int, span: float = 1.0, length: float = 1.5) -> None:
        if links < 2 or length <= span:
            raise ValueError("the chain needs two links or more, and to be longer than its span")
        self.links, self.span, self.length = links, span, length
        self.h = length / links
        nodes = links - 1
        self.n, self.m = 2 * nodes, links
        # Start: the two straight halves of a 'V' of the right length (its links have length h).
        s = np.arange(1, links) * self.h
        half = length / 2.0
        drop = np.sqrt(half**2 - (span / 2.0) ** 2) / half
        run = (span / 2.0) / half
        x = np.where(s <= half, s * run, span - (length - s) * run)
        y = -np.where(s <= half, s, length - s) * drop
        self.x0 = np.column_stack([x, y]).ravel()
        self.lbx = np.tile([0.0, -INF], nodes)
        self.ubx = np.tile([span, INF], nodes)
        self.lbg = self.ubg = np.zeros(self.m)
        # Link k joins nodes k and k+1; interior node i is variables 2(i-1) and 2(i-1)+1.
        rows, cols = [], []
        for k in range(links):
            for node in (k, k + 1):
                if 1 <= node <= nodes:
                    rows += [k, k]
                    cols += [2 * (node - 1), 2 * (node - 1) + 1]
        self.rows, self.cols = np.array(rows), np.array(cols)

    def points(self, v: np.ndarray) -> np.ndarray:
        """All nodes, endpoints included, (links + 1, 2)."""
        return np.vstack([[0.0, 0.0], v.reshape(-1, 2), [self.span, 0.0]])

    def objective(self, v: np.ndarray) -> float:
        return float(np.mean(v[1::2]))

    def gradient(self, v: np.ndarray) -> np.ndarray:
        grad = np.zeros(self.n)
        grad[1::2] = 1.0 / (self.links - 1)
        return grad

    def constraints(self, v: np.ndarray) -> np.ndarray:
        d = np.diff(self.points(v), axis=0)
        return (np.sum(d**2, axis=1) - self.h**2) / (2.0 * self.h)

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        return self.rows, self.cols

    def jacobian_values(self, v: np.ndarray) -> np.ndarray:
        d = np.diff(self.points(v), axis=0) / self.h        # dc_k/dp_k+1 = d_k, dc_k/dp_k = -d_k
        return np.concatenate([d[0], np.column_stack([-d[1:-1], d[1:-1]]).ravel(), -d[-1]])

    def catenary(self, x: np.ndarray) -> np.ndarray:
        """The continuous chain's height at x: a cosh((x - span/2)/a) - a cosh(span/(2a)),
        with 2 a sinh(span/(2a)) = length."""
        half = self.span / 2.0
        a = brentq(lambda a: 2.0 * a * np.sinh(half / a) - self.length, 1e-3 * self.span, 1e3 * self.span)
        return a * np.cosh((x - half) / a) - a * np.cosh(half / a)


class PendulumSwingUp:
    """A damped pendulum swung up from hanging at rest to upright at rest in a fixed time with
    least effort, by direct collocation with trapezoidal defects.

    theta'' = -(gravity/length) sin(theta) - damping theta' + u (per unit inertia). Variables
    per node k of ``nodes``: (theta_k, omega_k, u_k) interleaved, n = 3 nodes, with
    |u| <= torque and the end states fixed by equal bounds. Rows: the two trapezoidal defects of
    each interval (theta, then omega), then one power row |u_k omega_k| <= power per node;
    m = 3 nodes - 2. Objective: the trapezoidal integral of u^2 over the duration.
    """

    def __init__(self, nodes: int, duration: float = 4.0, torque: float = 4.0, power: float = 10.0,
                 gravity: float = 9.81, length: float = 1.0, damping: float = 0.1) -> None:
        self.nodes, self.duration, self.torque, self.power = nodes, duration, torque, power
        self.stiffness, self.damping = gravity / length, damping
        self.step = duration / (nodes - 1)
        self.n, self.m = 3 * nodes, 3 * nodes - 2
        t = np.linspace(0.0, duration, nodes)
        self.x0 = np.column_stack([np.pi * t / duration, np.full(nodes, np.pi / duration), np.zeros(nodes)]).ravel()
        self.lbx = np.tile([-INF, -INF, -torque], nodes)
        self.ubx = np.tile([INF, INF, torque], nodes)
        self.lbx[:2] = self.ubx[:2] = 0.0
        self.lbx[-3:-1] = self.ubx[-3:-1] = (np.pi, 0.0)
        intervals = nodes - 1
        self.lbg = np.concatenate([np.zeros(2 * intervals), np.full(nodes, -power)])
        self.ubg = np.concatenate([np.zeros(2 * intervals), np.full(nodes, power)])
        self.weights = np.full(nodes, self.step)
        self.weights[[0, -1]] /= 2.0
        # Pattern. Theta defect of interval k: theta_k, omega_k, theta_k+1, omega_k+1.
        # Omega defect: theta, omega, u at k and k+1. Power row k: omega_k, u_k.
        k = np.arange(intervals)
        base, nxt = 3 * k, 3 * k + 3
        theta_rows = np.repeat(2 * k, 4)
        theta_cols = np.column_stack([base, base + 1, nxt, nxt + 1]).ravel()
        omega_rows = np.repeat(2 * k + 1, 6)
        omega_cols = np.column_stack([base, base + 1, base + 2, nxt, nxt + 1, nxt + 2]).ravel()
        j = np.arange(nodes)
        power_rows = np.repeat(2 * intervals + j, 2)
        power_cols = np.column_stack([3 * j + 1, 3 * j + 2]).ravel()
        self.rows = np.concatenate([theta_rows, omega_rows, power_rows])
        self.cols = np.concatenate([theta_cols, omega_cols, power_cols])

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(theta, omega, u), each (nodes,)."""
        return x[0::3], x[1::3], x[2::3]

    def objective(self, x: np.ndarray) -> float:
        u = x[2::3]
        return float(self.weights @ u**2)

    def gradient(self, x: np.ndarray) -> np.ndarray:
        grad = np.zeros(self.n)
        grad[2::3] = 2.0 * self.weights * x[2::3]
        return grad

    def constraints(self, x: np.ndarray) -> np.ndarray:
        theta, omega, u = self.split(x)
        a = -self.stiffness * np.sin(theta) - self.damping * omega + u
        half = self.step / 2.0
        theta_defects = theta[1:] - theta[:-1] - half * (omega[:-1] + omega[1:])
        omega_defects = omega[1:] - omega[:-1] - half * (a[:-1] + a[1:])
        defects = np.column_stack([theta_defects, omega_defects]).ravel()
        return np.concatenate([defects, u * omega])

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        return self.rows, self.cols

    def jacobian_values(self, x: np.ndarray) -> np.ndarray:
        theta, omega, u = self.split(x)
        half = self.step / 2.0
        intervals = self.nodes - 1
        ones = np.ones(intervals)
        theta_rows = np.column_stack([-ones, -half * ones, ones, -half * ones]).ravel()
        da_dtheta = -self.stiffness * np.cos(theta)                   # da/domega = -damping, da/du = 1
        omega_rows = np.column_stack([
            -half * da_dtheta[:-1], -1.0 + half * self.damping * ones, -half * ones,
            -half * da_dtheta[1:], 1.0 + half * self.damping * ones, -half * ones]).ravel()
        power_rows = np.column_stack([u, omega]).ravel()
        return np.concatenate([theta_rows, omega_rows, power_rows])
