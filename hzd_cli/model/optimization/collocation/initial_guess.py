"""Starting trajectories for the transcription: every collocation variable of every domain.

Two ways, each giving a :class:`Guess`:

* :func:`from_closed_loop` — one simulated step of the closed loop of a gait from its state on
  the last guard (a warm start: feasible up to the collocation's discretization error);
* :func:`from_walking_functions` — a kinematic reconstruction from the walking functions alone
  (Zhao (43) in least squares): at each point's time t the configuration whose outputs equal
  y_d(t), whose velocity output equals p0 + v_hip t and whose first contact sits at the
  origin, the other contacts on the ground as far as they can be; rates and accelerations
  from the outputs' derivatives; inputs and contact forces from the inverse dynamics. No
  simulation: it starts a robot that has no gait yet (a rough, infeasible start that the NLP
  solver repairs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation import hermite_simpson as hs
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances

#: Gauss-Newton iterations and weights of the reconstruction's rows (outputs 1; contacts heavier:
#: the stance contact must hold, the others only where the outputs allow).
RECONSTRUCTION_ITERATIONS = 30
FIRST_CONTACT_WEIGHT, OTHER_CONTACT_WEIGHT, DAMPING = 30.0, 3.0, 1e-6


@dataclass
class DomainGuess:
    """One domain's variables at its 2 K + 1 points: duration [s], q, v, a (P, nv), u (P, m),
    constraint forces lam (P, k) [N, N m]."""

    duration: float
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    lam: np.ndarray


@dataclass
class Guess:
    """A whole step: the gait, its tau offset p0 [m], each domain's variables, and after each
    impact edge the post-impact velocity (nv,) and impulse (k,) [N s] (None for smooth edges)."""

    gait: Gait
    p0: float
    domains: list[DomainGuess]
    v_plus: list[np.ndarray | None]
    impulses: list[np.ndarray | None]


def from_closed_loop(loop: ClosedLoop, x_minus: np.ndarray, fractions: list[np.ndarray],
                     tolerances: Tolerances = Tolerances(rtol=1e-10, atol=1e-10, max_domain_time=3.0)) -> Guess:
    """Sample one simulated step from x^- (the state on the last domain's guard) at the points of
    domains cut into intervals of the given fractions (each (K,))."""
    system = loop.system
    sim = Simulator(loop, tolerances)
    last = len(system) - 1
    q, v, impact = system.reset(last, x_minus[:loop.n], x_minus[loop.n:])
    x = np.concatenate([q, v])
    p0 = loop.tau_start(x)
    domains, v_plus, impulses = [], [], []
    t = 0.0
    for i, f in enumerate(fractions):
        seg = sim.flow(i, x, t, p0, 0, record=True, fractions=hs.point_fractions(f))
        evals = [loop.evaluate(i, xs, p0, None) for xs in seg.x]
        domains.append(DomainGuess(float(seg.t[-1] - seg.t[0]), seg.x[:, :loop.n].copy(), seg.x[:, loop.n:].copy(),
                                   np.array([e.xdot[loop.n:] for e in evals]), np.array([e.u for e in evals]),
                                   np.array([e.wrench for e in evals])))
        qe, ve, impact = system.reset(i, seg.x[-1][:loop.n], seg.x[-1][loop.n:])
        v_plus.append(None if impact is None else impact.v_plus.copy())
        impulses.append(None if impact is None else impact.impulse.copy())
        x, t = np.concatenate([qe, ve]), float(seg.t[-1])
    return anchored(Guess(loop.gait, p0, domains, v_plus, impulses), system)


def anchored(guess: Guess, system: HybridSystem) -> Guess:
    """The guess moved along x so that the first domain's first contact starts at x = 0."""
    robot = system.robot
    point = robot.description.contacts[system.domains[0].contacts[0]].point
    dx = float(robot.point_position(guess.domains[0].q[0], point)[0])
    for d in guess.domains:
        d.q[:, robot.coordinate_index("base_x")] -= dx
    return guess


def from_walking_functions(system: HybridSystem, gait: Gait, p0: float, durations: list[float],
                           fractions: list[np.ndarray], q_start: np.ndarray) -> Guess:
    """Reconstruct a step from the walking functions (module docstring); ``q_start`` seeds the
    first Gauss-Newton solve (e.g. the robot's guard seed relabelled)."""
    robot = system.robot
    domains, q_prev, t0 = [], np.asarray(q_start, float), 0.0
    names = (gait.velocity_output, *gait.outputs)
    for i, (T, f) in enumerate(zip(durations, fractions)):
        times = t0 + T * hs.point_fractions(f)
        contacts = system.domains[i].contacts
        point = robot.description.contacts[contacts[0]].point
        anchor = 0.0 if i == 0 else float(robot.point_position(q_prev, point)[0])
        qs, vs, as_ = [], [], []
        for t in times:
            q_prev = _configuration(robot, gait, names, p0, t, contacts, q_prev, anchor)
            v, a = _rates(robot, gait, names, t, contacts, q_prev)
            qs.append(q_prev)
            vs.append(v)
            as_.append(a)
        q, v, a = np.array(qs), np.array(vs), np.array(as_)
        u, lam = _inverse_dynamics(system, i, q, v, a)
        domains.append(DomainGuess(T, q, v, a, u, lam))
        t0 += T
    v_plus, impulses = [], []
    for i, d in enumerate(domains):
        if not system.domains[i].spec.impact:
            v_plus.append(None)
            impulses.append(None)
            continue
        _, _, impact = system.reset(i, d.q[-1], d.v[-1])
        v_plus.append(impact.v_plus.copy())
        impulses.append(impact.impulse.copy())
    return Guess(gait, p0, domains, v_plus, impulses)


def _configuration(robot, gait: Gait, names: tuple[str, ...], p0: float, t: float, contacts: tuple[str, ...],
                   q: np.ndarray, anchor: float) -> np.ndarray:
    """Gauss-Newton on outputs = y_d(t), velocity output = p0 + v_hip t, contacts on the ground, the
    first contact at x = ``anchor`` [m] (where the previous domain left it)."""
    q = q.copy()
    zero = np.zeros(robot.nv)
    targets = [p0 + gait.v_hip * t] + [gait.desired(n, t)[0] for n in names[1:]]
    for _ in range(RECONSTRUCTION_ITERATIONS):
        kin = RobotKinematics(robot, q, zero)
        rows = [output(n)(kin) for n in names]
        res = [np.array([y.value - target for y, target in zip(rows, targets)])]
        jac = [np.array([y.J for y in rows])]
        J, _, pos, slices = contact_constraints(kin, contacts)
        if contacts:
            pos[slices[contacts[0]].start] -= anchor
        weights = np.full(pos.size, OTHER_CONTACT_WEIGHT)
        weights[:robot.closure_matrix.shape[0]] = FIRST_CONTACT_WEIGHT
        if contacts:
            weights[slices[contacts[0]]] = FIRST_CONTACT_WEIGHT
        keep = _ground_rows(robot, contacts, slices, pos.size)
        res.append(weights[keep] * pos[keep])
        jac.append(weights[keep, None] * J[keep])
        r, A = np.concatenate(res), np.vstack(jac)
        step = np.linalg.solve(A.T @ A + DAMPING * np.eye(robot.nv), -A.T @ r)
        q += step
        if np.max(np.abs(step)) < 1e-12:
            break
    return q


def _ground_rows(robot, contacts: tuple[str, ...], slices: dict[str, slice], size: int) -> np.ndarray:
    """Constraint rows that a position reconstruction holds: closures, the first contact's
    components, and the heights and pitches (not the x) of the other contacts."""
    keep = list(range(robot.closure_matrix.shape[0]))
    for k, role in enumerate(contacts):
        components = robot.description.contacts[role].type
        rows = list(range(slices[role].start, slices[role].stop))
        if k > 0 and components in ("point", "flat"):
            rows = rows[1:]                                       # drop x: where the foot is is free
        keep += rows
    return np.array(keep, dtype=int)


def _rates(robot, gait: Gait, names: tuple[str, ...], t: float, contacts: tuple[str, ...],
           q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """v and a in least squares from the outputs' first and second derivatives at t (tau = t) and
    the held contacts at rest (J v = 0, J a + J' v = 0)."""
    zero = np.zeros(robot.nv)
    kin = RobotKinematics(robot, q, zero)
    rows = [output(n)(kin) for n in names]
    Jy = np.array([y.J for y in rows])
    d1 = np.array([gait.v_hip] + [gait.desired(n, t)[1] for n in names[1:]])
    d2 = np.array([0.0] + [gait.desired(n, t)[2] for n in names[1:]])
    J, _, _, _ = contact_constraints(kin, contacts)
    A = np.vstack([Jy, FIRST_CONTACT_WEIGHT * J])
    v = np.linalg.lstsq(A, np.concatenate([d1, np.zeros(J.shape[0])]), rcond=None)[0]
    kin = RobotKinematics(robot, q, v)
    rows = [output(n)(kin) for n in names]
    _, drift, _, _ = contact_constraints(kin, contacts)
    b = np.concatenate([d2 - np.array([y.drift for y in rows]), -FIRST_CONTACT_WEIGHT * drift])
    return v, np.linalg.lstsq(A, b, rcond=None)[0]


def _inverse_dynamics(system: HybridSystem, i: int, q: np.ndarray, v: np.ndarray,
                      a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """u, lam from M a + h - tau_passive = B u + Jc^T lam at each point: u the least-norm input that
    realizes the acceleration's part outside range(Jc^T) (the controller's choice where the inputs
    outnumber the degrees of freedom), lam the rest, both in least squares."""
    robot, domain = system.robot, system.domains[i]
    us, lams = [], []
    for qk, vk, ak in zip(q, v, a):
        tau = pin.rnea(robot.model, robot.dynamics_data, qk, vk, ak).copy()
        passive = robot.passive_forces(qk, vk)
        if passive is not None:
            tau -= passive
        J, _, _, _ = contact_constraints(RobotKinematics(robot, qk, vk), domain.contacts)
        P = np.eye(robot.nv) - J.T @ np.linalg.pinv(J.T) if J.size else np.eye(robot.nv)
        u = np.linalg.lstsq(P @ domain.B, P @ tau, rcond=None)[0]
        us.append(u)
        lams.append(np.linalg.lstsq(J.T, tau - domain.B @ u, rcond=None)[0] if J.size else np.zeros(0))
    return np.array(us), np.array(lams)

