"""The SLIP-inspired optimization of ATRIAS, Zhao Appendix B, (59)-(63), SC1-SC9.

Parameters beta = (alpha, theta_z^-, theta_z_dot^-), shape (n_alpha + 4 + 5,):

* alpha = (v_hip [m/s], the 7 ECWF parameters (Zhao (26)) of each of the four position
  outputs of Ex. 10 in the order of :data:`OUTPUTS`): 29 numbers;
* theta_z^- [rad]: the pre-impact zero-dynamics configuration coordinates. With the stance
  foot at the origin (2 equations) and the guard h = swing ankle height = 0 (SC1, 1 equation)
  the 7 rigid coordinates (x, z, pitch, thigh and shin of both legs; the motors are fixed
  by y2 = 0, the rotors, lower legs and four-bars by the closures) keep 4 free ones:
  :data:`ZD_POSITIONS` = torso pitch, stance thigh, stance shin, swing thigh;
* theta_z_dot^- [rad/s]: the 7 rigid rates less the 2 stance-foot rows: 5 free ones,
  :data:`ZD_RATES` = those four and the swing shin.

Zhao's count (R^36) differs only in the model (his 11 coordinates, ours 19 with the
rotors and the four-bar links held by closures; the zero dynamics are the same).

Pre-impact point (60)-(61): x^- = (vartheta, vartheta_dot) on PZ of single support, built by
:class:`SurfacePoints` with ``on_guard``, ``fixed`` = theta_z^-, ``fixed_rates`` =
theta_z_dot^-. The tau offset is y_sa(R Delta_theta vartheta) (the impact leaves the
positions unchanged): tau = 0 at the post-impact state. The rigid part of vartheta depends
on theta_z^- only, so the offset follows from one solve and a second solve makes the
motors consistent with it.

Constraints, evaluated by integrating the closed loop (for these under-actuated domains
the zero dynamics, Zhao (38)) from Delta(x^-) through double support and single support
(:class:`Simulator`, two ``flow`` calls):

* equalities: SC1 guard height at x^-; SC3 y2 and SC4 dy2 of double support at the
  post-impact state (4 + 4); SC9 touch-down angle = alpha_TD; and **periodicity**: theta_z
  and theta_z_dot at the end of single support equal theta_z^-, theta_z_dot^- (4 + 5).
  Zhao leaves periodicity to a posterior Poincare check, but SC1-SC9 alone do not make
  beta a gait: the step that starts at Delta(x^-) need not end at x^-. With it, x^- is a
  fixed point of the Poincare map restricted to PZ (and, PZ being invariant by SC3/SC4,
  of the full map);
* inequalities (margins, >= 0 where satisfied; forces divided by the weight m g): SC2
  transversality (-dh/dt at x^-); SC5 trailing-foot normal force in double support (not at
  its guard, where it vanishes); SC6 stance normal force in single support and (needed for
  admissibility) in double support; SC7 friction mu F_z -+ F_x of every held foot; SC8
  swing-foot height inside single support; plus the normal impulse of the trailing foot at
  the impact (the plastic impact holds it: it must push), the step length (strike ahead of
  the stance foot) and both domains lasting a positive time. Forces are sampled at fixed
  fractions of each domain's duration (:data:`FRACTIONS`), interpolated from the recorded
  samples, so the constraints are continuous in beta.

Touch-down angle phi_TD(x^-) [rad]: the angle to the ground of the line from the landing
(swing) foot to the robot's centre of mass at x^-, atan2(z_com - z_foot, x_foot - x_com):
the definition of ``slip.touchdown_foot`` (the SLIP's foot lands r0 cos(alpha_TD) ahead of
the mass).

Cost (59): sum over the SLIP samples k of (x^S_k - x_com(t^S_k))^2 + (z^S_k - z_com(t^S_k))^2
[m^2], where p_com(t) is the robot's centre of mass computed kinematically from the
desired outputs y_d(tau = t^S_k, alpha) with the springs undeflected (links = motors), the
torso at its pre-impact pitch theta_z^-[0] and the stance foot at the origin (Zhao's
approximation: motor angles approximate link angles; t^S is used as tau). The optimizer
minimizes it times :data:`COST_SCALE`.

Solver: SLSQP with one shared forward-difference Jacobian of all constraints per iterate
(each column one simulated step) and the cost's own forward differences.

Status (measured on this 2-core machine, eps = 100, kinematic start): one evaluation (a
simulated step recorded at 400 Hz plus the forces) takes 0.20 s, an iteration 10-13 s;
after 40 iterations (653 s, 1704 evaluations) SLSQP had NOT converged (max |eq| 4.6, worst
margin -0.19, cost 0.15 m^2 against 0.0022 m^2 at the start); its first steps raise the
violation (3.1 -> 11 -> 20 -> 36). No feasible beta has been found yet.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.errors import HzdError
from hzd_cli.model.closed_loop import ClosedLoop
from hzd_cli.model.contact_dynamics import normal_index
from hzd_cli.model.controller import output_state
from hzd_cli.model.function_fit import fit_function
from hzd_cli.model.gait import Gait
from hzd_cli.model.hybrid_system import HybridSystem
from hzd_cli.model.multi_domain_gait import DifferenceJacobians, MultiDomainResult, solve_slsqp
from hzd_cli.model.robot_kinematics import RobotKinematics
from hzd_cli.model.simulator import Segment, Simulator, Tolerances
from hzd_cli.model.surface_point import SurfaceConditions, SurfacePoints, velocity_output_value
from hzd_cli.model.walking_functions import walking_function

#: Position outputs of Zhao Ex. 10 (robots/atrias/robot.yaml ``outputs:``), in alpha's order.
OUTPUTS = ("theta_msl", "theta_mnsl", "theta_msk", "theta_mnsk")
#: The zero-dynamics coordinates theta_z^- and rates theta_z_dot^- (module docstring).
ZD_POSITIONS = ("base_pitch", "{stance}_thigh", "{stance}_shin", "{swing}_thigh")
ZD_RATES = ZD_POSITIONS + ("{swing}_shin",)
#: Fractions of each domain's duration where forces and heights are constrained.
FRACTIONS = np.linspace(0.0, 1.0, 13)[1:-1]
#: Integration settings of the optimization's steps (measured: ~0.2 s per step at 1e-8).
TOLERANCES = Tolerances(rtol=1e-9, atol=1e-9, max_domain_time=1.5)
#: Recording rate of the integrated step [Hz] (forces are interpolated between samples).
RATE = 400.0
#: Forward-difference step of the constraint Jacobian (integration noise ~1e-9 / 1e-5).
FD_STEP = 1e-5
#: Factor on the cost (59) [1/m^2] inside the solver.
COST_SCALE = 10.0
#: Margin value used for every constraint when the step cannot be simulated.
FAILED = -1.0
GRAVITY = 9.81


@dataclass
class Evaluation:
    """Everything at one beta: cost (59), named constraints, the designed state and step."""

    cost: float
    eq_names: list[str]
    eq: np.ndarray
    ineq_names: list[str]
    ineq: np.ndarray
    gait: Gait | None
    x_minus: np.ndarray | None
    segments: tuple[Segment, Segment] | None
    error: str = ""


def _resolve(robot, names: tuple[str, ...]) -> list[int]:
    sides = robot.description.sides
    return [robot.coordinate_index(n.format(**sides)) for n in names]


def rigid_configuration(robot, pitch: float, stance: tuple[float, float], swing: tuple[float, float]) -> np.ndarray:
    """q (nq,) with the links equal to the motors (springs undeflected) and the stance foot at the origin.

    Args:
        pitch: Torso pitch [rad].
        stance, swing: (virtual leg angle (m2 + m1)/2, knee m2 - m1) of each leg relative to the torso [rad].
    """
    sides = robot.description.sides
    q = np.zeros(robot.nq)
    q[robot.coordinate_index("base_pitch")] = pitch
    for role, (leg, knee) in (("stance", stance), ("swing", swing)):
        side = sides[role]
        thigh, shin = leg + 0.5 * knee, leg - 0.5 * knee
        for joint, value in (("thigh", thigh), ("shin", shin), ("thigh_motor", thigh), ("shin_motor", shin),
                             ("thigh_rotor", 50.0 * thigh), ("shin_rotor", 50.0 * shin),
                             ("lower_leg", shin - thigh), ("four_bar", thigh - shin)):
            q[robot.coordinate_index(f"{side}_{joint}")] = value
    foot = robot.point_position(q, "stance_ankle")
    q[robot.coordinate_index("base_x")] -= foot[0]
    q[robot.coordinate_index("base_z")] -= foot[1]
    return q


def center_of_mass(robot, q: np.ndarray) -> np.ndarray:
    """World (x, z) of the robot's centre of mass [m]."""
    com = pin.centerOfMass(robot.model, robot.dynamics_data, q)
    return np.array([com[0], com[2]])


def touchdown_angle(robot, q: np.ndarray) -> float:
    """phi_TD [rad]: angle to the ground of the line from the swing foot to the CoM (SC9)."""
    com = center_of_mass(robot, q)
    foot = robot.point_position(q, "swing_ankle")
    return math.atan2(com[1] - foot[1], foot[0] - com[0])


class SlipInspiredProblem:
    """Problem (63) in beta (module docstring).

    Args:
        system: ATRIAS's ``multi_domain`` cycle (double support, single support).
        reference: SLIP samples (t [s], x [m], z [m]), each (K,), stance foot at x = 0, t = 0 at touch-down.
        touchdown: alpha_TD [rad].
        template: A gait with the four outputs (its parameters are replaced by beta's).
        epsilon: Controller gain [1/s].
        mu: Friction coefficient of SC7.
    """

    def __init__(self, system: HybridSystem, reference: tuple[np.ndarray, np.ndarray, np.ndarray], touchdown: float,
                 template: Gait, *, epsilon: float, mu: float, tolerances: Tolerances = TOLERANCES) -> None:
        self.system, self.robot = system, system.robot
        self.t_ref, self.x_ref, self.z_ref = (np.asarray(a, dtype=float) for a in reference)
        self.touchdown = float(touchdown)
        self.template = system.gait_for(template.with_tau_offset(None))
        self.epsilon, self.mu, self.tol = float(epsilon), float(mu), tolerances
        self.n_alpha = self.template.vector().size
        self.zd_q, self.zd_v = _resolve(self.robot, ZD_POSITIONS), _resolve(self.robot, ZD_RATES)
        self.points = SurfacePoints(system)
        self.weight = self.robot.total_mass * GRAVITY
        self._cache: dict[bytes, Evaluation] = {}
        self._q_guess = self.points.seed("stance_foot")
        self.evaluations = 0

    # -- beta ------------------------------------------------------------------
    def beta(self, gait: Gait, x_minus: np.ndarray) -> np.ndarray:
        """beta (n,) from a gait and a pre-impact state."""
        n = self.robot.nq
        self._q_guess = x_minus[:n].copy()
        return np.concatenate([self.template.with_vector(gait.vector()).vector(), x_minus[self.zd_q],
                               x_minus[n:][self.zd_v]])

    def split(self, beta: np.ndarray) -> tuple[Gait, np.ndarray, np.ndarray]:
        """(gait without offset, theta_z^- (4,), theta_z_dot^- (5,))."""
        k = self.n_alpha
        return self.template.with_vector(beta[:k]), beta[k:k + 4], beta[k + 4:k + 9]

    # -- (60)-(61) -------------------------------------------------------------
    def pre_impact(self, beta: np.ndarray) -> tuple[Gait, np.ndarray]:
        """The gait with its tau offset and x^- (2 nv,) on S_e cap PZ of single support."""
        gait, qz, vz = self.split(beta)
        cond = SurfaceConditions(on_guard=True, fixed=tuple(zip(self.zd_q, map(float, qz))),
                                 fixed_rates=tuple(zip(self.zd_v, map(float, vz))))
        q = self._q_guess.copy()
        q[self.zd_q] = qz
        offset = velocity_output_value(self.robot, gait, self.robot.relabel @ q)
        for _ in range(3):
            q = self._motors_from_outputs(gait, offset, q)
            q = self.points.configuration(1, gait, offset, cond, q)
            new = velocity_output_value(self.robot, gait, self.robot.relabel @ q)
            if abs(new - offset) < 1e-13:
                break
            offset = new
        gait = gait.with_tau_offset(offset)
        q = self.points.configuration(1, gait, offset, cond, q)
        v = self.points.velocity(1, gait, offset, q, cond)
        self._q_guess = q.copy()
        return gait, np.concatenate([q, v])

    def _motors_from_outputs(self, gait: Gait, offset: float, q: np.ndarray) -> np.ndarray:
        """q with the motors (and rotors) at y_d(tau(q)): Newton's start near its root (the rotors
        turn 50 times the motors, so a far start would crawl under surface_point's step limit)."""
        robot = self.robot
        tau = (velocity_output_value(robot, gait, q) - offset) / gait.v_hip
        y = {n: gait.desired(n, tau)[0] for n in OUTPUTS}
        target = rigid_configuration(robot, 0.0, (y["theta_msl"], y["theta_msk"]), (y["theta_mnsl"], y["theta_mnsk"]))
        q = q.copy()
        for side in robot.description.sides.values():
            for link in ("thigh", "shin"):
                for suffix in ("_motor", "_rotor"):
                    j = robot.coordinate_index(f"{side}_{link}{suffix}")
                    q[j] = target[j]
        return q

    # -- cost (59) -------------------------------------------------------------
    def com_curve(self, gait: Gait, pitch: float, t: np.ndarray) -> np.ndarray:
        """p_com (K, 2) [m] from y_d(t, alpha) (module docstring)."""
        out = np.empty((t.size, 2))
        for k, tk in enumerate(t):
            y = {n: gait.desired(n, float(tk))[0] for n in OUTPUTS}
            q = rigid_configuration(self.robot, pitch, (y["theta_msl"], y["theta_msk"]),
                                    (y["theta_mnsl"], y["theta_mnsk"]))
            out[k] = center_of_mass(self.robot, q)
        return out

    def slip_cost(self, beta: np.ndarray) -> float:
        """Cost_SLIP (59) [m^2]."""
        gait, qz, _ = self.split(beta)
        com = self.com_curve(gait, float(qz[0]), self.t_ref)
        return float(np.sum((self.x_ref - com[:, 0]) ** 2 + (self.z_ref - com[:, 1]) ** 2))

    # -- constraints -----------------------------------------------------------
    def evaluate(self, beta: np.ndarray) -> Evaluation:
        """Cached evaluation of everything at beta."""
        key = np.asarray(beta, dtype=float).tobytes()
        if key not in self._cache:
            if len(self._cache) > 200:
                self._cache.clear()
            self._cache[key] = self._evaluate(np.asarray(beta, dtype=float))
            self.evaluations += 1
        return self._cache[key]

    def _evaluate(self, beta: np.ndarray) -> Evaluation:
        cost = self.slip_cost(beta)
        eq_names, ineq_names = self._names()
        try:
            gait, x_minus = self.pre_impact(beta)
            eq, ineq, segments = self._constraints(gait, x_minus, beta)
        except (HzdError, np.linalg.LinAlgError, FloatingPointError, ValueError) as error:
            eq = np.ones(len(eq_names))
            return Evaluation(cost, eq_names, eq, ineq_names, np.full(len(ineq_names), FAILED), None, None, None,
                              f"{type(error).__name__}: {error}")
        return Evaluation(cost, eq_names, eq, ineq_names, ineq, gait, x_minus, segments)

    def _names(self) -> tuple[list[str], list[str]]:
        eq = (["SC1_guard"] + [f"SC3_y2[{n}]" for n in OUTPUTS] + [f"SC4_dy2[{n}]" for n in OUTPUTS]
              + ["SC9_touchdown_angle"] + [f"periodic_q[{n}]" for n in ZD_POSITIONS]
              + [f"periodic_v[{n}]" for n in ZD_RATES])
        ineq = ["SC2_transversality", "impact_impulse_trailing_foot", "step_length", "double_support_time",
                "single_support_time"]
        for k in range(FRACTIONS.size):
            ineq += [f"SC5_trailing_normal_force[{k}]", f"SC6_stance_normal_force_ds[{k}]",
                     f"SC6_stance_normal_force[{k}]", f"SC8_swing_foot_height[{k}]"]
            ineq += [f"SC7_friction_{c}[{k}]" for c in ("ds_stance_fwd", "ds_stance_back", "ds_trailing_fwd",
                                                         "ds_trailing_back", "stance_fwd", "stance_back")]
        return eq, ineq

    def _constraints(self, gait: Gait, x_minus: np.ndarray, beta: np.ndarray):
        robot, n = self.robot, self.robot.nq
        _, qz, vz = self.split(beta)
        loop = ClosedLoop(self.system, gait, self.epsilon)
        kin = RobotKinematics(robot, x_minus[:n], x_minus[n:])
        swing_z = kin.point("swing_ankle")[1]
        q_plus, v_plus, impact = self.system.reset(1, x_minus[:n], x_minus[n:])
        x_plus = np.concatenate([q_plus, v_plus])
        post = output_state(RobotKinematics(robot, q_plus, v_plus), loop.gait, loop.gait.outputs_of(0),
                            gait.tau_offset)
        sim = Simulator(loop, self.tol, samples_per_second=RATE)
        double = sim.flow(0, x_plus, 0.0, gait.tau_offset, 0, record=True)
        single = sim.flow(1, double.x[-1], float(double.t[-1]), gait.tau_offset, 0, record=True)
        end = single.x[-1]
        eq = np.concatenate([[swing_z.value], [y.value for y in post.y2], [y.rate for y in post.y2],
                             [touchdown_angle(robot, x_minus[:n]) - self.touchdown],
                             end[:n][self.zd_q] - qz, end[n:][self.zd_v] - vz])
        ds = self._forces(loop, double, ("stance_foot", "swing_foot"))
        ss = self._forces(loop, single, ("stance_foot",))
        heights = self._interp(single, np.array([robot.point_position(x[:n], "swing_ankle")[1] for x in single.x]))
        strike = robot.point_position(x_minus[:n], "swing_ankle")[0] - robot.point_position(x_minus[:n],
                                                                                              "stance_ankle")[0]
        ineq = [-swing_z.rate, impact.normal_impulse("stance_foot") / (self.weight * 0.01), strike,
                double.t[-1] - double.t[0], single.t[-1] - single.t[0]]
        mu = self.mu
        for k in range(FRACTIONS.size):
            (fx_s, fz_s), (fx_t, fz_t) = ds["stance_foot"][k], ds["swing_foot"][k]
            fx, fz = ss["stance_foot"][k]
            ineq += [fz_t, fz_s, fz, heights[k] * 10.0,
                     mu * fz_s - fx_s, mu * fz_s + fx_s, mu * fz_t - fx_t, mu * fz_t + fx_t, mu * fz - fx, mu * fz + fx]
        return eq, np.asarray(ineq, dtype=float), (double, single)

    @staticmethod
    def _interp(seg: Segment, values: np.ndarray) -> np.ndarray:
        s = (seg.t - seg.t[0]) / max(seg.t[-1] - seg.t[0], 1e-12)
        return np.interp(FRACTIONS, s, values)

    def _forces(self, loop: ClosedLoop, seg: Segment, roles: tuple[str, ...]) -> dict[str, np.ndarray]:
        """Contact role -> (F_x, F_z) / (m g) at :data:`FRACTIONS` of the segment, (len, 2)."""
        rec = {r: [] for r in roles}
        for x in seg.x:
            ev = loop.evaluate(seg.domain, x, seg.tau_start, None)
            for r in roles:
                f = ev.wrench[ev.dynamics.contact_rows[r]]
                rec[r].append((f[0], f[normal_index(self.robot, r)]))
        return {r: np.stack([self._interp(seg, np.array(v)[:, c] / self.weight) for c in (0, 1)], axis=1)
                for r, v in rec.items()}

    # -- solver interface ------------------------------------------------------
    def cost(self, beta: np.ndarray) -> float:
        return COST_SCALE * self.slip_cost(beta)

    def cost_gradient(self, beta: np.ndarray) -> np.ndarray:
        f0, g = self.cost(beta), np.zeros(beta.size)
        for j in range(self.n_alpha + 1):  # the cost depends on alpha and the pitch only
            e = np.zeros(beta.size)
            e[j] = 1e-7
            g[j] = (self.cost(beta + e) - f0) / 1e-7
        return g

    def equalities(self, beta: np.ndarray) -> np.ndarray:
        return self.evaluate(beta).eq

    def inequalities(self, beta: np.ndarray) -> np.ndarray:
        return self.evaluate(beta).ineq


def optimize_slip_inspired(system: HybridSystem, reference: tuple[np.ndarray, np.ndarray, np.ndarray],
                           touchdown: float, start: tuple[Gait, np.ndarray], *, epsilon: float = 100.0,
                           max_iterations: int = 60, mu: float = 0.8, tolerances: Tolerances = TOLERANCES,
                           label: str = "slip-inspired") -> MultiDomainResult:
    """Solve (63) by SLSQP from ``start`` (gait, x^-), e.g. :func:`kinematic_start`.

    Args:
        system: ATRIAS's ``multi_domain`` cycle.
        reference: SLIP CoM samples (t [s], x [m], z [m]) of one step from touch-down (``ComTrajectory``).
        touchdown: The SLIP's touch-down angle alpha_TD [rad] (SC9).
        epsilon: Controller gain [1/s]; mu: friction coefficient of SC7.
        label: Prefix of the progress lines (one per iteration, on a terminal's stderr).
    """
    gait0, x0 = start
    problem = SlipInspiredProblem(system, reference, touchdown, gait0, epsilon=epsilon, mu=mu, tolerances=tolerances)
    beta0 = problem.beta(gait0, x0)
    jacobians = DifferenceJacobians(problem, FD_STEP)      # one shared column sweep for both constraint sets
    sol, seconds = solve_slsqp(problem, beta0, label=label, max_iterations=max_iterations,
                               cost_gradient=problem.cost_gradient, ftol=1e-9, jacobians=jacobians)
    return result_at(problem, sol.x, bool(sol.success), str(sol.message), int(sol.nit), seconds)


def result_at(problem: SlipInspiredProblem, beta: np.ndarray, converged: bool, message: str, iterations: int,
              seconds: float, tolerance: float = 1e-6) -> MultiDomainResult:
    """The :class:`MultiDomainResult` at beta (curves over the SLIP's times and the robot's step)."""
    ev = problem.evaluate(beta)
    if ev.gait is None:
        raise HzdError(f"the SLIP-inspired optimization ended where the step cannot be simulated ({ev.error})")
    eqs = dict(zip(ev.eq_names, np.abs(ev.eq).tolist()))
    ineqs = dict(zip(ev.ineq_names, ev.ineq.tolist()))
    _, qz, vz = problem.split(beta)
    com = problem.com_curve(ev.gait, float(qz[0]), problem.t_ref)
    n = problem.robot.nq
    step_t = np.concatenate([s.t for s in ev.segments])
    step_com = np.array([center_of_mass(problem.robot, x[:n]) for s in ev.segments for x in s.x])
    extras = {f"theta_z[{k}]": float(v) for k, v in zip(ZD_POSITIONS, qz)}
    extras.update({f"theta_z_dot[{k}]": float(v) for k, v in zip(ZD_RATES, vz)})
    feasible = max(eqs.values()) < tolerance and min(ineqs.values()) >= -tolerance
    curves = {"t": problem.t_ref, "com_x_robot": com[:, 0], "com_z_robot": com[:, 1], "com_x_slip": problem.x_ref,
              "com_z_slip": problem.z_ref, "step_t": step_t, "step_com_x": step_com[:, 0],
              "step_com_z": step_com[:, 1]}
    return MultiDomainResult(ev.gait, ev.x_minus, extras, ev.cost, eqs, ineqs, converged and feasible, message,
                             iterations, problem.evaluations, seconds, curves)


# -- starts ---------------------------------------------------------------------
def kinematic_start(system: HybridSystem, reference, touchdown_length: float, *, clearance: float = 0.07,
                    com_above_hip: float = 0.1055) -> tuple[Gait, np.ndarray]:
    """A start from a kinematic SLIP-like motion: hip = SLIP CoM - (0, com_above_hip), torso upright,
    stance foot at 0, trailing foot at -L in double support, then a cosine swing to +L with a
    sine clearance bump [m]; ECWFs fitted to the four outputs by state-based time; x^- from the
    motion's end with springs undeflected. ``reference`` also holds the lift-off time: (t, x, z, t_lo).

    Args:
        touchdown_length: Step length L [m] (the SLIP's).
    """
    t, x, z, t_lo = reference
    robot = system.robot
    T, L = float(t[-1]), float(touchdown_length)
    hz = np.asarray(z) - com_above_hip
    s = np.clip((t - t_lo) / (T - t_lo), 0.0, 1.0)
    fx, fz = -L + L * (1.0 - np.cos(np.pi * s)), clearance * np.sin(np.pi * s)
    y = {"theta_msl": np.arctan2(-x, hz), "theta_msk": 2.0 * np.arccos(np.hypot(x, hz)),
         "theta_mnsl": np.arctan2(fx - x, hz - fz), "theta_mnsk": 2.0 * np.arccos(np.hypot(fx - x, hz - fz))}
    v_hip = float((x[-1] - x[0]) / T)
    tau = (x - x[0]) / v_hip
    fn = walking_function("ecwf")
    params = {n: fit_function(fn, tau, y[n]).params for n in OUTPUTS}
    gait = system.gait_for(Gait("p_hip", v_hip, OUTPUTS, {n: "ecwf" for n in OUTPUTS}, params))
    ends = [rigid_configuration(robot, 0.0, (y["theta_msl"][k], y["theta_msk"][k]),
                                (y["theta_mnsl"][k], y["theta_mnsk"][k])) for k in (-2, -1)]
    v = (ends[1] - ends[0]) / (t[-1] - t[-2])
    return gait, np.concatenate([ends[1], v])
