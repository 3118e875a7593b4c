"""Poincare return map, its fixed point and its Jacobian, Ames Sect. 2 / Zhao (44)-(50).

P(x) = phi(T_I(Delta(x)), Delta(x)) maps a state on the guard S of the last domain to the
state on S one step (one pass through the domain cycle) later. States are written in
local coordinates of S: for the configuration an orthonormal basis of the null space of
the Jacobian of (loop closures, stance contacts, guard function h), for the velocity that
of the closures and contacts, so that a perturbation keeps the stance contacts on the
ground and at rest and the swing point on the ground (Ames's 7 coordinates for the kneed
biped); a perturbed state is projected back onto S exactly (Gauss-Newton on the
positions, the velocity projection). A level walk is invariant to translation along x:
each image is shifted back so that its stance contact lies where the reference's does.

Jacobian by central differences: with integration tolerance tol the map is known to
about tol, so the difference quotient has truncation error ~ h^2 |P'''| and noise ~ tol/h;
for tol = 1e-10 a step h = 1e-4 (in radians and rad/s) keeps both near 1e-7, while
h = 1e-6 would let the noise reach 1e-4 and produce spurious eigenvalues.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import InfeasibleError
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.robot.kinematics import RobotKinematics

#: Default central-difference step of the Jacobian (see the module docstring).
DEFAULT_STEP = 1e-4
#: Charts re-centred at Newton's iterate before the fixed point is accepted.
RECENTRING_ROUNDS = 4
#: Plain iterations x <- P(x) tried before Newton, kept while each shrinks |P(x) - x| by CONTRACTION or
#: more: a strongly contracting map reaches its fixed point so at one simulated step per iteration, where
#: each Newton round costs a difference Jacobian (2 k + 1 steps).
MAP_ITERATIONS = 8
CONTRACTION = 0.25


def section_point(domain) -> str:
    """The point whose height is the guard of a Poincare section (a foot strike)."""
    kind, target = domain.spec.guard
    if kind != "height":
        raise InfeasibleError(f"the last domain's guard is a {kind} guard; the Poincare section must be a "
                              "height guard (a foot strike)", domain=domain.name)
    return target


def _null_space(J: np.ndarray) -> np.ndarray:
    """Orthonormal basis (n, n - rank) of the null space of J (k, n)."""
    if J.shape[0] == 0:
        return np.eye(J.shape[1])
    _, s, vt = np.linalg.svd(J)
    rank = int(np.sum(s > 1e-10 * s[0]))
    return vt[rank:].T


def central_difference_jacobian(f: Callable[[np.ndarray], np.ndarray], x: np.ndarray, h: float) -> np.ndarray:
    """J[:, j] = (f(x + h e_j) - f(x - h e_j)) / (2 h)."""
    columns = []
    for j in range(x.size):
        e = np.zeros_like(x)
        e[j] = h
        columns.append((f(x + e) - f(x - e)) / (2.0 * h))
    return np.stack(columns, axis=1)


def newton_fixed_point(f: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, jacobian: np.ndarray, *,
                       tol: float = 1e-9, iterations: int = 8, image: np.ndarray | None = None
                       ) -> tuple[np.ndarray, int, float]:
    """Fixed point of f by the chord method: x <- x - (J - I)^-1 (f(x) - x); ``image`` is f(x0) when known.

    Returns:
        The fixed point, the number of iterations and the final residual |f(x) - x|_inf.
    """
    step_matrix = jacobian - np.eye(x0.size)
    x = x0.copy()
    residual = (f(x) if image is None else image) - x
    k = 0
    while np.max(np.abs(residual)) > tol and k < iterations:
        x = x - np.linalg.solve(step_matrix, residual)
        residual = f(x) - x
        k += 1
    return x, k, float(np.max(np.abs(residual)))


@dataclass
class Chart:
    """Local coordinates delta of states near x_ref on the constraint manifold of one domain.

    Attributes:
        x_ref: Reference state (2 nv,).
        basis_q: Orthonormal basis of the configuration directions (nq, k).
        basis_v: Orthonormal basis of the velocity directions (nv, l).
        anchor: Values of the closures and contact positions held fixed.
        x_index: Index of the base x coordinate (translation along the walk).
        guard_point: Point whose height is the section's guard function.
    """

    robot: object
    contacts: tuple[str, ...]
    x_ref: np.ndarray
    basis_q: np.ndarray
    basis_v: np.ndarray
    anchor: np.ndarray
    x_index: int
    guard_point: str

    @classmethod
    def at(cls, robot, contacts: tuple[str, ...], x_ref: np.ndarray, guard_point: str) -> "Chart":
        n = robot.nq
        J, _, pos, _ = contact_constraints(RobotKinematics(robot, x_ref[:n], x_ref[n:]), contacts)
        chart = cls(robot, contacts, x_ref.copy(), np.zeros((n, 0)), _null_space(J), pos,
                    robot.coordinate_index("base_x"), guard_point)
        J_q, _ = chart._position_constraints(x_ref[:n])
        chart.basis_q = _null_space(J_q)
        return chart

    @property
    def dimension(self) -> int:
        return self.basis_q.shape[1] + self.basis_v.shape[1]

    def _position_constraints(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Jacobian and residual of (closures, contacts) = anchor and guard height = 0."""
        kin = RobotKinematics(self.robot, q, np.zeros(self.robot.nv))
        J, _, pos, _ = contact_constraints(kin, self.contacts)
        h = kin.point(self.guard_point)[1]
        return np.vstack([J, h.J[None, :]]), np.concatenate([pos - self.anchor, [h.value]])

    def state(self, delta: np.ndarray) -> np.ndarray:
        """The state on the section with local coordinates delta."""
        n, k = self.robot.nq, self.basis_q.shape[1]
        q = self.x_ref[:n] + self.basis_q @ delta[:k]
        v = self.x_ref[n:] + self.basis_v @ delta[k:]
        for _ in range(20):
            J, err = self._position_constraints(q)
            if np.max(np.abs(err)) < 1e-14:
                break
            q = q - np.linalg.lstsq(J, err, rcond=None)[0]
        J, *_ = contact_constraints(RobotKinematics(self.robot, q, v), self.contacts)
        v = v - np.linalg.lstsq(J, J @ v, rcond=None)[0]
        return np.concatenate([q, v])

    def aligned(self, x: np.ndarray) -> np.ndarray:
        """The state (2 nv,) shifted along x so that its first stance contact lies on the reference's."""
        n = self.robot.nq
        _, _, pos, _ = contact_constraints(RobotKinematics(self.robot, x[:n], x[n:]), self.contacts)
        shifted = np.array(x, dtype=float)
        shifted[self.x_index] += self.anchor[0] - pos[self.robot.closure_matrix.shape[0]]
        return shifted

    def coordinates(self, x: np.ndarray) -> np.ndarray:
        """Local coordinates of a state, after shifting it along x onto the reference's contacts."""
        n = self.robot.nq
        d = self.aligned(x) - self.x_ref
        return np.concatenate([self.basis_q.T @ d[:n], self.basis_v.T @ d[n:]])


@dataclass
class StabilityResult:
    """Fixed point and Jacobian of the Poincare map.

    Attributes:
        fixed_point: State on the guard (2 nv,).
        jacobian: DP in local coordinates (k, k).
        eigenvalues: Its eigenvalues (complex), sorted by decreasing magnitude.
        newton_iterations: Chord iterations; residual: |P(x*) - x*| in local coordinates.
        distance: |x* - x_start| (the given point's distance to the numerical fixed point).
        step: Finite-difference step h.
        chart: The local coordinates of ``jacobian`` (and of its eigenvectors). The null-space
            bases of a chart are only defined up to a rotation, so a chart built again at
            ``fixed_point`` may use other coordinates.
        map_iterations: Plain iterations x <- P(x) before Newton (:func:`iterated_start`).
    """

    fixed_point: np.ndarray
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    newton_iterations: int
    residual: float
    distance: float
    step: float
    chart: Chart
    map_iterations: int = 0

    @property
    def magnitudes(self) -> np.ndarray:
        return np.abs(self.eigenvalues)

    @property
    def stable(self) -> bool:
        return bool(np.max(self.magnitudes) < 1.0)


def iterated_start(return_map: Callable[[np.ndarray], np.ndarray], robot, contacts: tuple[str, ...],
                   guard_point: str, x: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, int]:
    """Newton's start: x after up to MAP_ITERATIONS plain iterations of P, each kept while |P(x) - x|
    (in the chart at x) shrinks by CONTRACTION or more, shifted along the walk back onto x's contacts;
    returns it, its image P(it) and the number of iterations kept."""
    start = Chart.at(robot, contacts, x, guard_point)
    image = return_map(x)
    residual, kept = float(np.max(np.abs(start.coordinates(image)))), 0
    while residual > tol and kept < MAP_ITERATIONS:
        candidate = start.aligned(image)
        after = return_map(candidate)
        shrunk = float(np.max(np.abs(Chart.at(robot, contacts, candidate, guard_point).coordinates(after))))
        if not shrunk <= CONTRACTION * residual:
            break
        x, image, residual, kept = candidate, after, shrunk, kept + 1
    return x, image, kept


def stability(return_map: Callable[[np.ndarray], np.ndarray], robot, contacts: tuple[str, ...], guard_point: str,
              x_start: np.ndarray, *, step: float = DEFAULT_STEP, tol: float = 1e-9) -> StabilityResult:
    """Fixed point by Newton from x_start and the eigenvalues of DP there.

    Args:
        return_map: P on full states (2 nv,) -> (2 nv,).
        robot: The robot.
        contacts: Contacts held in the domain whose guard is the Poincare section.
        guard_point: The point whose height is that guard.
        x_start: A state on the section near the fixed point (e.g. the optimizer's).
        step: Finite-difference step h.
        tol: Newton tolerance on |P(x) - x| in local coordinates.
    """
    x, image, plain = iterated_start(return_map, robot, contacts, guard_point, x_start, tol)
    iterations = 0
    for _ in range(RECENTRING_ROUNDS):
        # the chart is linear: far from its centre coordinates(state(d)) != d, so Newton is
        # re-run in a chart centred at its last iterate until the correction is small
        chart = Chart.at(robot, contacts, x, guard_point)
        local = lambda d, c=chart: c.coordinates(return_map(c.state(d)))  # noqa: E731
        zero = np.zeros(chart.dimension)
        jac = central_difference_jacobian(local, zero, step)
        known = None if image is None else chart.coordinates(image)
        delta, k, residual = newton_fixed_point(local, zero, jac, tol=tol, image=known)
        iterations, image = iterations + k, None
        if not residual < max(tol, 1e-6):
            raise InfeasibleError(f"Newton's method did not find a fixed point of the Poincare map "
                                  f"(residual {residual:.2e} after {iterations} iterations)",
                                  hint="the gait may be unstable or far from periodic; try the optimizer's point")
        x = chart.state(delta)
        if np.max(np.abs(delta)) <= 10 * step:
            break
    else:
        chart = Chart.at(robot, contacts, x, guard_point)
        local = lambda d, c=chart: c.coordinates(return_map(c.state(d)))  # noqa: E731
        jac = central_difference_jacobian(local, np.zeros(chart.dimension), step)
        residual = float(np.max(np.abs(local(np.zeros(chart.dimension)))))
    eig = np.linalg.eigvals(jac)
    eig = eig[np.argsort(-np.abs(eig))]
    return StabilityResult(x, jac, eig, iterations, residual, float(np.linalg.norm(x - x_start)), step, chart,
                           plain)
