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

The pre-impact point is built from beta alone (:meth:`SlipInspiredProblem._rigid_guess`
starts the Newton solves from theta_z^-), so an evaluation does not depend on earlier ones
and a saved beta rebuilds its gait in a fresh process.

Constraints, evaluated by integrating the closed loop (for these under-actuated domains
the zero dynamics, Zhao (38)) from Delta(x^-) through double support and single support
(:class:`Simulator` ``flow`` for double support; single support by
:meth:`SlipInspiredProblem.single_support`, which arms the strike guard once the swing foot
has risen :data:`CLEARANCE` above the ground and is ``flow`` from there):

* equalities: SC1 guard height at x^-; SC3 y2 and SC4 dy2 of double support at the
  post-impact state (4 + 4); SC9 touch-down angle = alpha_TD; **periodicity**: theta_z
  and theta_z_dot at the end of single support equal theta_z^-, theta_z_dot^- (4 + 5);
  and **SC7 at lift-off**: the trailing foot's tangential force / m g = 0 where its normal
  force reaches 0 (the double-support guard). Zhao leaves periodicity to a posterior
  Poincare check, but SC1-SC9 alone do not make beta a gait: the step that starts at
  Delta(x^-) need not end at x^-. With it, x^- is a fixed point of the Poincare map
  restricted to PZ (and, PZ being invariant by SC3/SC4, of the full map). SC7 at lift-off
  is the limit of the friction cone |F_x| <= mu F_z at the guard; without it the released
  tangential force makes the inputs jump at lift-off (measured at the kinematic start:
  F_x = -0.71 m g, input jumps up to 20 N m, swing-foot acceleration -148 m/s^2) and the
  foot dips below the ground (1 mm) before it rises, so that the Simulator, whose strike
  guard is armed from the start, ends single support after 1e-8 s;
* inequalities (margins, >= 0 where satisfied; forces divided by the weight m g): SC2
  transversality (-dh/dt at x^-); SC5 trailing-foot normal force in double support (not at
  its guard, where it vanishes); SC6 stance normal force in single support and (needed for
  admissibility) in double support; SC7 friction mu F_z -+ F_x of every held foot; SC8
  swing-foot height inside single support [m x 10], also at :data:`EARLY_FRACTIONS` just
  after lift-off [mm] (the foot must rise, not dip); plus the normal impulse of the trailing
  foot at the impact in :data:`IMPULSE_UNIT` (the plastic impact holds it: it must push),
  the step length (strike ahead of the stance foot) and both domains lasting a positive
  time. Forces are sampled at fixed fractions of each domain's duration
  (:data:`FRACTIONS`), interpolated from the recorded samples by cubic splines, so the
  constraints are continuous in beta.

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

Solver (:func:`optimize_slip_inspired`): phase one finds a feasible beta from the constraints
alone (:func:`feasibility_rounds` of :func:`restore_feasibility_broyden`: trust-region
Gauss-Newton on (eq, min(ineq - margin, 0)) in parameters scaled by where each one's
linearization holds (:func:`curvature_scales`), Broyden updates between forward-difference
Jacobians, second-order corrections, rounds alternating the weight of the rate rows); then,
optionally, SLSQP on the cost from the feasible point inside a box of those scales.

Why not SLSQP from the start (measured): SLSQP's full steps leave the region where the
step is linear (see below) and its first iterates raise the violation 3.1 -> 11 -> 20 -> 36;
40 iterations (653 s) ended at max |eq| 4.6. The map beta -> step is smooth but strongly
nonlinear and ill-conditioned:

* the springs are undamped and the legs' links light (swing-leg mode ~120 rad/s, body
  bounce ~27 rad/s), so the end state depends on theta_z^- and on the knee constants a7
  with curvatures up to 2e6 (the linearization of a7 of either knee holds over 4e-4 rad,
  of theta_z_dot^- over ~1 rad/s: :func:`curvature_scales`);
* near a solution the residual lies along 3-6 directions of singular values 3e-3..4e-2 of
  the scaled Jacobian against a largest of 1.5e3 (row combinations of the torso-pitch and
  leg periodicity with SC3 y2 and SC9), so the Gauss-Newton step is 1-4 scaled units long
  while the model holds over ~0.05: the iteration crawls (~1 % per step) along a curved
  valley. Continuation r(x) = (1 - t) r(x0) (tried, not kept) fails from the kinematic
  start (with its ~20 violated force samples the active system is over-determined) and in
  the valley its Newton corrections converged only for increments of t below ~1e-3;
* forward differences need FD_STEP = 1e-7: at 1e-5 (as before) the Jacobian is wrong along
  those weak directions (a step predicted to remove 1 % of the residual added 100 %);
* linear interpolation of the recorded forces made the margins jump with the sample grid;
  cubic splines remove that.

Status (measured on this 2-core machine, one process, eps = 100; one evaluation 0.45-0.7 s,
a Jacobian ~20 s):
* kinematic start (:func:`kinematic_start`): max |eq| 4.8 (periodic rates up to 4.8 rad/s,
  SC4 1.1 rad/s, SC7 at lift-off 0.71 m g) and 20 force and height samples violated (the
  stance foot pulls on the ground mid-step, -0.71 m g; the trailing foot dips 1 mm);
* ``.venv/bin/python bench/bench_slip_inspired.py --seconds 300`` (this default path,
  :func:`feasibility_rounds`): 300 s, 77 steps, 13 Jacobians, 605 evaluations, max |eq|
  9.4e-3 (torso-pitch periodicity; leg periodicity 7.8e-3, SC3 4.0e-3, SC9 1.4e-3, rates
  <= 3e-3), every inequality >= 9e-5. NOT feasible;
* best point, from that kind of run continued in rounds of 240-320 s (unweighted 300 s
  from the start to 1.55e-2, then rate weights 0.05, 1, 0.05, 1, 1: 30 min in all): max |eq|
  4.5e-4 (periodic stance thigh 4.5e-4, pitch 3.4e-4, SC9 1.4e-4, SC3 <= 5.7e-5, rates
  <= 2.3e-5), every inequality >= 1e-4; it walks 10 steps in :class:`Simulator` with the
  admissibility checks (steps of 0.367-0.373 s; the first step's end matches the problem's
  periodicity residual, by the 10th the zero-dynamics state is 2e-2 rad and 1.6 rad/s away:
  not a fixed point, and the step map's entries reach ~700 rad/s per rad), but it is not
  feasible to 1e-6;
* the earlier SLSQP from the kinematic start: 40 iterations, 653 s, max |eq| 4.6.

No feasible beta has been found yet: convergence is linear and slow in the valley above
(each 300 s round roughly halves the violation near 1e-3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

from hzd_cli.errors import HzdError, SimulationError
from hzd_cli.io.progress import progress
from hzd_cli.model.closed_loop import ClosedLoop
from hzd_cli.model.contact_dynamics import contact_constraints, normal_index
from hzd_cli.model.controller import output_state
from hzd_cli.model.function_fit import fit_function
from hzd_cli.model.gait import Gait
from hzd_cli.model.hybrid_system import HybridSystem
from hzd_cli.model.feasibility import largest_violation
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
#: Extra early fractions of single support where the swing-foot height is constrained (SC8): the
#: foot must rise from lift-off, not dip first.
EARLY_FRACTIONS = np.array([0.005, 0.01, 0.02, 0.04])
#: Swing-foot height [m] above which the single-support guard (foot strike) is armed, see
#: :meth:`SlipInspiredProblem.single_support`.
CLEARANCE = 0.003
#: Integration settings of the optimization's steps (measured: ~0.2 s per step at 1e-8).
TOLERANCES = Tolerances(rtol=1e-9, atol=1e-9, max_domain_time=1.5)
#: Recording rate of the integrated step [Hz] (forces are interpolated between samples).
RATE = 400.0
#: Forward-difference step of the constraint Jacobian (relative: h = FD_STEP max(1, |beta_k|)).
#: Measured: 1e-7 agrees with central differences at 1e-6; 1e-5 does not (see module docstring).
FD_STEP = 1e-7
#: Unit of the trailing foot's impact impulse [N s]. The legs' knees are held by springs only,
#: which transmit no impulse, so the trailing foot feels only the impulse of its light lower
#: links (measured ~1e-5 N s against ~0.4 N s on the landing foot); its sign still decides
#: admissibility (Simulator rejects a pulling impact), so the margin is counted in this unit.
IMPULSE_UNIT = 1e-5
#: Weight of the rate rows [rad/s] against the position rows in the weighted rounds of phase one
#: (:func:`feasibility_rounds`): about 1 / (the springs' lowest frequency, ~20 rad/s).
RATE_WEIGHT = 0.05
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
        self.evaluations = 0

    # -- beta ------------------------------------------------------------------
    def beta(self, gait: Gait, x_minus: np.ndarray) -> np.ndarray:
        """beta (n,) from a gait and a pre-impact state."""
        n = self.robot.nq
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
        q = self._rigid_guess(qz)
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
        return gait, np.concatenate([q, v])

    def _rigid_guess(self, qz: np.ndarray) -> np.ndarray:
        """q (nq,) with the rigid coordinates of x^- from theta_z^- alone (a start for the
        Newton solves of :meth:`pre_impact`, independent of earlier evaluations).

        The four links of theta_z^- are set, the swing shin is found by a scalar Newton
        iteration on the guard height (SC1), the stance foot is put at the origin and the
        motors at the links (springs undeflected)."""
        robot = self.robot
        pitch, st_thigh, st_shin, sw_thigh = (float(v) for v in qz)
        stance = (0.5 * (st_thigh + st_shin), st_thigh - st_shin)

        def height(sw_shin: float) -> tuple[float, np.ndarray]:
            q = rigid_configuration(robot, pitch, stance, (0.5 * (sw_thigh + sw_shin), sw_thigh - sw_shin))
            return robot.point_position(q, "swing_ankle")[1], q

        shin = sw_thigh - stance[1]            # start: the swing knee bent like the stance knee
        for _ in range(30):
            h = height(shin)[0]
            if abs(h) < 1e-13:
                break
            slope = (height(shin + 1e-7)[0] - h) / 1e-7
            shin -= float(np.clip(h / slope if slope != 0.0 else 0.0, -0.2, 0.2))
        return height(shin)[1]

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
        eq += ["SC7_liftoff_tangential_force"]
        ineq = ["SC2_transversality", "impact_impulse_trailing_foot", "step_length", "double_support_time",
                "single_support_time"]
        for k in range(FRACTIONS.size):
            ineq += [f"SC5_trailing_normal_force[{k}]", f"SC6_stance_normal_force_ds[{k}]",
                     f"SC6_stance_normal_force[{k}]", f"SC8_swing_foot_height[{k}]"]
            ineq += [f"SC7_friction_{c}[{k}]" for c in ("ds_stance_fwd", "ds_stance_back", "ds_trailing_fwd",
                                                         "ds_trailing_back", "stance_fwd", "stance_back")]
        ineq += [f"SC8_swing_foot_height_early[{f:g}]" for f in EARLY_FRACTIONS]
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
        liftoff = loop.evaluate(0, double.x[-1], gait.tau_offset, None)
        tangential = liftoff.wrench[liftoff.dynamics.contact_rows["swing_foot"]][0] / self.weight
        single = self.single_support(sim, double.x[-1], float(double.t[-1]), gait.tau_offset)
        end = single.x[-1]
        eq = np.concatenate([[swing_z.value], [y.value for y in post.y2], [y.rate for y in post.y2],
                             [touchdown_angle(robot, x_minus[:n]) - self.touchdown],
                             end[:n][self.zd_q] - qz, end[n:][self.zd_v] - vz, [tangential]])
        ds = self._forces(loop, double, ("stance_foot", "swing_foot"))
        ss = self._forces(loop, single, ("stance_foot",))
        z_swing = np.array([robot.point_position(x[:n], "swing_ankle")[1] for x in single.x])
        heights = self._interp(single, z_swing)
        strike = robot.point_position(x_minus[:n], "swing_ankle")[0] - robot.point_position(x_minus[:n],
                                                                                              "stance_ankle")[0]
        ineq = [-swing_z.rate, impact.normal_impulse("stance_foot") / IMPULSE_UNIT, strike,
                double.t[-1] - double.t[0], single.t[-1] - single.t[0]]
        mu = self.mu
        for k in range(FRACTIONS.size):
            (fx_s, fz_s), (fx_t, fz_t) = ds["stance_foot"][k], ds["swing_foot"][k]
            fx, fz = ss["stance_foot"][k]
            ineq += [fz_t, fz_s, fz, heights[k] * 10.0,
                     mu * fz_s - fx_s, mu * fz_s + fx_s, mu * fz_t - fx_t, mu * fz_t + fx_t, mu * fz - fx, mu * fz + fx]
        ineq += list(self._interp(single, z_swing, EARLY_FRACTIONS) * 1000.0)
        return eq, np.asarray(ineq, dtype=float), (double, single)

    def single_support(self, sim: Simulator, x0: np.ndarray, t0: float, tau_start: float) -> Segment:
        """The single-support flow from lift-off x0 (2 nv,) at t0 [s] to foot strike.

        The trailing foot leaves the ground with zero height and rate, so the strike guard
        (swing ankle height crossing 0 downwards) is armed only once the foot has risen to
        :data:`CLEARANCE`: the first part integrates the same closed loop up to that height,
        the second is :meth:`Simulator.flow`. Where the foot rises from lift-off (SC8 early
        heights > 0, and the tangential force of the trailing foot zero at lift-off so that
        the inputs are continuous) this is the motion :class:`Simulator` integrates; where it
        dips first, the dip shows in the early SC8 margins instead of ending the step at once.
        """
        loop, robot, n = sim.loop, self.robot, self.robot.nq
        kin0 = RobotKinematics(robot, x0[:n], x0[n:])
        _, _, anchor, _ = contact_constraints(kin0, loop.system.domains[1].contacts)

        def rhs(_t: float, x: np.ndarray) -> np.ndarray:
            return loop.evaluate(1, x, tau_start, anchor).xdot

        def cleared(_t: float, x: np.ndarray) -> float:
            return robot.point_position(x[:n], "swing_ankle")[1] - CLEARANCE

        cleared.terminal, cleared.direction = True, 1.0
        sol = solve_ivp(rhs, (t0, t0 + self.tol.max_domain_time), x0, method="DOP853", rtol=self.tol.rtol,
                        atol=self.tol.atol, events=cleared, dense_output=True)
        if sol.status != 1 or len(sol.t_events[0]) == 0:
            raise SimulationError(f"the swing foot did not rise to {CLEARANCE} m after lift-off", step=0, time=float(sol.t[-1]),
                                  domain=loop.system.domains[1].name, reason="guard_not_reached")
        t1, x1 = float(sol.t_events[0][0]), sol.y_events[0][0]
        rest = sim.flow(1, x1, t1, tau_start, 0, record=True)
        count = max(2, int(np.ceil((t1 - t0) * sim.rate)) + 1)
        ts = np.linspace(t0, t1, count)
        xs = sol.sol(ts).T
        xs[-1] = x1
        return Segment(0, 1, np.concatenate([ts, rest.t[1:]]), np.concatenate([xs, rest.x[1:]]), tau_start)

    @staticmethod
    def _interp(seg: Segment, values: np.ndarray, fractions: np.ndarray = FRACTIONS) -> np.ndarray:
        """values (N,) at the segment's samples -> at ``fractions`` of its duration, by a cubic
        spline: the samples lie on a grid whose size changes with the duration, and linear
        interpolation makes the margins jump where it does (by up to dt^2 |f''| / 8, ~1e-2 m g
        for forces oscillating at the springs' 30-100 rad/s at 400 Hz), which stalls Newton."""
        s = (seg.t - seg.t[0]) / max(seg.t[-1] - seg.t[0], 1e-12)
        keep = np.concatenate([[True], np.diff(s) > 1e-12])
        if np.count_nonzero(keep) < 4:
            return np.interp(fractions, s[keep], values[keep])
        return CubicSpline(s[keep], values[keep])(fractions)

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


@dataclass
class FeasibilityResult:
    """Outcome of :func:`restore_feasibility_broyden`.

    Attributes:
        x: The last accepted iterate (n,).
        feasible: max |eq| <= tol and every inequality >= 0 at x.
        violation: max(max |eq|, -min ineq) at x.
        iterations: Trial steps; jacobians: full difference Jacobians; evaluations: constraint
            evaluations (one simulated step each); seconds: wall-clock time [s].
        history: (seconds, violation) after every accepted step.
        scale: The parameter scales of the trust region (n,).
    """

    x: np.ndarray
    feasible: bool
    violation: float
    iterations: int
    jacobians: int
    evaluations: int
    seconds: float
    history: list[tuple[float, float]]
    scale: np.ndarray


def _difference_jacobian(fun, x: np.ndarray, f0: np.ndarray, step: float) -> tuple[np.ndarray, int]:
    """Forward-difference Jacobian (m, n) of fun at x, h_k = step max(1, |x_k|); returns it and n
    (the evaluations spent)."""
    columns = []
    for k in range(x.size):
        h = step * max(1.0, abs(x[k]))
        xk = x.copy()
        xk[k] += h
        columns.append((fun(xk) - f0) / h)
    return np.column_stack(columns), x.size


def _trust_region_step(svd: tuple[np.ndarray, np.ndarray, np.ndarray], b: np.ndarray, radius: float) -> np.ndarray:
    """argmin |b + A dz| over |dz| <= radius (minimum norm), from the thin SVD (U, s, V^T) of A.

    The Gauss-Newton (pseudo-inverse) step where it fits, else the Levenberg-Marquardt step
    -V s / (s^2 + lam) U^T b with lam found by bisection so that |dz| = radius."""
    U, sig, Vt = svd
    keep = sig > 1e-10 * sig[0]
    U, sig, Vt = U[:, keep], sig[keep], Vt[keep]
    c = U.T @ b
    dz = -Vt.T @ (c / sig)
    if np.linalg.norm(dz) > radius:
        lo, hi = 0.0, float(sig[0] * np.linalg.norm(c) / radius)
        for _ in range(60):
            lam = 0.5 * (lo + hi)
            dz = -Vt.T @ (sig * c / (sig ** 2 + lam))
            lo, hi = (lam, hi) if np.linalg.norm(dz) > radius else (lo, lam)
    return dz


def curvature_scales(fun, x: np.ndarray, f0: np.ndarray, base: np.ndarray, relative: float = 1e-4,
                     step: float = FD_STEP) -> tuple[np.ndarray, np.ndarray]:
    """Forward-difference Jacobian (m, n) of fun at x and the scale of each parameter over which
    its linearization holds (2 n evaluations).

    J_k = (f(x + h1 e_k) - f(x)) / h1 with h1 = step max(1, |x_k|) (:data:`FD_STEP`); with
    h2 = relative base_k the curvature c_k = 2 |f(x + h2 e_k) - f(x) - h2 J_k| / h2^2 (2-norms
    over the rows), and the scale |J_k| / c_k is the step along e_k at which the quadratic
    term of the Taylor series equals the linear one, clipped to [1e-4 base_k, base_k]. For
    ATRIAS these scales differ by four orders of magnitude: the knee constants a7 (the legs'
    spring preload and the bounce it drives) are valid over 4e-4 rad, the rates of
    theta_z_dot^- over 1 rad/s.
    """
    J, scales = np.empty((f0.size, x.size)), np.empty(x.size)
    for k in range(x.size):
        h1, h2 = step * max(1.0, abs(x[k])), relative * base[k]
        e = np.zeros(x.size)
        e[k] = h1
        J[:, k] = (fun(x + e) - f0) / h1
        e[k] = h2
        curvature = 2.0 * float(np.linalg.norm(fun(x + e) - f0 - h2 * J[:, k])) / h2 ** 2
        scales[k] = float(np.linalg.norm(J[:, k])) / max(curvature, 1e-300)
    return J, np.clip(scales, 1e-4 * base, base)


def restore_feasibility_broyden(problem: "SlipInspiredProblem", x0: np.ndarray, *, scale: np.ndarray | None = None,
                                tol: float = 1e-7, margin: float = 1e-4, max_seconds: float = 300.0,
                                radius: float = 0.3, refresh: int = 8, weights: np.ndarray | None = None,
                                label: str = "slip-inspired", clock=None) -> FeasibilityResult:
    """Phase one of (63): a trust-region Gauss-Newton solve of the constraints alone.

    Residual r(x) = (eq(x), min(ineq(x) - margin, 0)): the equalities and the inequalities
    violated or within ``margin`` of their bound (driven to the margin, so that the point
    found keeps every inequality strictly satisfied). Each trial step minimizes the
    linearized |r + J dx|^2 with |dx / scale|_2 <= radius (the exact trust-region step from
    the SVD of the scaled Jacobian; for these under-determined systems the minimum-norm
    Gauss-Newton step where it fits). J holds the Jacobian of all constraint rows; it is a
    forward-difference Jacobian (n simulated steps) at the start and after ``refresh``
    steps or two failed trial steps in a row, and is otherwise kept up to date by Broyden's
    rank-one update from each trial (one simulated step). A rejected trial (actual / predicted
    decrease of |r|^2 <= 0.1) gets one second-order correction: the part of r(x + dx) the
    linear model did not predict is removed by a further step from the same SVD. The
    simulated steps are so nonlinear (the undamped springs) that the trust region stays
    small; Broyden's updates make those small steps cheap. Accepted steps are reported by
    :func:`hzd_cli.io.progress.progress`.

    Args:
        problem: Has ``equalities(x)`` (m_e,) and ``inequalities(x)`` (m_i,), margins >= 0.
        x0: Start (n,).
        scale: Parameter scales (n,) of the trust region's norm (default: :func:`curvature_scales`
            at x0, whose forward differences are then the first Jacobian).
        tol: Target of max |eq| [the rows' units]; margin: target of the inequalities (>= margin).
        max_seconds: Wall-clock budget [s].
        radius: Initial trust radius in the scaled norm.
        refresh: Broyden steps before a new difference Jacobian.
        weights: Positive row weights (m_e + m_i,) of the residual (default 1); ``margin``
            applies to the weighted rows, ``tol`` and the reported violation to the unweighted.
        clock: Time source [s] (default ``time.perf_counter``).
    """
    import time
    clock = clock or time.perf_counter
    t0 = clock()
    evaluations = [0]

    n_eq = problem.equalities(x0).size
    w = np.ones(n_eq + problem.inequalities(x0).size) if weights is None else np.asarray(weights, dtype=float)

    def both(x: np.ndarray) -> np.ndarray:
        """All constraint rows at x, weighted (the tolerances apply to the weighted rows)."""
        evaluations[0] += 1
        return w * np.concatenate([problem.equalities(x), problem.inequalities(x)])

    def residual(f: np.ndarray) -> np.ndarray:
        return np.concatenate([f[:n_eq], np.minimum(f[n_eq:] - margin, 0.0)])

    def violation_of(f: np.ndarray) -> float:
        f = f / w
        return largest_violation(f[:n_eq], f[n_eq:])

    def done(f: np.ndarray) -> bool:
        return float(np.max(np.abs(f[:n_eq] / w[:n_eq]))) <= tol and float(np.min(f[n_eq:])) >= 0.0

    x, f = np.asarray(x0, dtype=float).copy(), both(x0)
    if scale is None:
        J, scale = curvature_scales(both, x, f, np.maximum(np.abs(x), 0.1))
    else:
        J = _difference_jacobian(both, x, f, FD_STEP)[0]
    jacobians, since_refresh, failures, iterations = 1, 0, 0, 0
    history = [(clock() - t0, violation_of(f))]
    while not done(f) and clock() - t0 < max_seconds:
        iterations += 1
        active = np.concatenate([np.ones(n_eq, dtype=bool), f[n_eq:] - margin < 0.0])
        A, b = J[active] * scale, residual(f)[active]
        svd = np.linalg.svd(A, full_matrices=False)
        dz = _trust_region_step(svd, b, radius)
        r = residual(f)
        trials = [dz]
        accepted = None
        for attempt in range(2):                             # the step, then its second-order correction
            dx = scale * dz
            x_new = x + dx
            f_new = both(x_new)
            ok = problem.evaluate(x_new).gait is not None
            if ok:                                           # Broyden's update of every row
                J = J + np.outer(f_new - f - J @ dx, dz) / float(dz @ dz) / scale[None, :]
            r_new = residual(f_new)
            predicted = float(np.sum(b ** 2) - np.sum((b + A @ trials[0]) ** 2))
            actual = float(np.sum(r ** 2) - np.sum(r_new ** 2))
            rho = actual / predicted if predicted > 0.0 else -1.0
            if ok and rho > 0.1:
                accepted = (x_new, f_new, rho)
                break
            if not ok or attempt == 1:
                break
            # second-order correction: remove the part of r(x + dx) the linear model did not
            # predict (the curvature of the well-determined rows) by one more step from x + dx
            error = r_new[active] - (b + A @ trials[0])
            dz = trials[0] + _trust_region_step(svd, error, radius)
            trials.append(dz)
        step = float(np.linalg.norm(trials[0]))
        if accepted is not None:
            x, f, rho = accepted
            failures = 0
            history.append((clock() - t0, violation_of(f)))
            progress(f"{label}: feasibility step {iterations}, constraint violation {history[-1][1]:.2e}, "
                     f"radius {radius:.3g}, {history[-1][0]:.0f} s")
            if rho > 0.75 and step > 0.9 * radius:
                radius *= 2.0
        else:
            failures += 1
            radius = 0.3 * step
        since_refresh += 1
        if (since_refresh >= refresh or failures >= 2) and not done(f) and clock() - t0 < max_seconds:
            J = _difference_jacobian(both, x, f, FD_STEP)[0]
            jacobians, since_refresh, failures = jacobians + 1, 0, 0
    return FeasibilityResult(x, done(f), violation_of(f), iterations, jacobians, evaluations[0], clock() - t0, history,
                             scale)


def rate_rows(problem: "SlipInspiredProblem") -> np.ndarray:
    """Mask (m_e + m_i,) of the equality rows in [rad/s]: SC4 dy2 and the periodic rates."""
    eq, ineq = problem._names()
    return np.array([n.startswith(("SC4_", "periodic_v")) for n in eq] + [False] * len(ineq))


def feasibility_rounds(problem: "SlipInspiredProblem", x0: np.ndarray, *, max_seconds: float = 300.0,
                       round_seconds: float = 150.0, rate_weight: float = RATE_WEIGHT, tol: float = 1e-7,
                       label: str = "slip-inspired") -> FeasibilityResult:
    """Phase one of (63): :func:`restore_feasibility_broyden` in rounds of ``round_seconds``,
    alternating the weight of the rate rows (:func:`rate_rows`) between ``rate_weight`` and 1.

    The residual left where a single solve crawls is mostly in the positions (torso-pitch
    and leg periodicity, SC3, SC9), along directions of small singular values; the rate rows
    are the most nonlinear ones (the springs' 20-120 rad/s). With the rates weighted down
    (rates of ~omega times the position errors cost as much as those), the steps move the
    positions further before the rates' curvature rejects them; the next round at weight 1
    brings the rates back (measured from a point at max |eq| 1.55e-2: a weighted round of
    300 s took the position rows to 6e-3, the unweighted one after it every row to 1.6e-3;
    unweighted rounds from a similar point stalled at 1.3e-2). The parameter scales of the
    first round are kept.
    """
    import time
    t0 = time.perf_counter()
    rates = rate_rows(problem)
    x, scale, total = np.asarray(x0, dtype=float), None, None
    weighted = True
    while True:
        left = max_seconds - (time.perf_counter() - t0)
        if left <= 0.0 and total is not None:
            break
        w = np.where(rates, rate_weight if weighted else 1.0, 1.0)
        res = restore_feasibility_broyden(problem, x, scale=scale, tol=tol,
                                          max_seconds=max(min(round_seconds, left), 0.0),
                                          weights=w, label=label)
        if total is None:
            total = res
        else:
            total = FeasibilityResult(res.x, res.feasible, res.violation, total.iterations + res.iterations,
                                      total.jacobians + res.jacobians, total.evaluations + res.evaluations, 0.0,
                                      total.history + [(h[0] + total.seconds, h[1]) for h in res.history], res.scale)
        total.seconds = time.perf_counter() - t0
        x, scale, weighted = res.x, res.scale, not weighted
        if res.feasible:
            break
    return total


def optimize_slip_inspired(system: HybridSystem, reference: tuple[np.ndarray, np.ndarray, np.ndarray],
                           touchdown: float, start: tuple[Gait, np.ndarray] | np.ndarray, *, epsilon: float = 100.0,
                           max_iterations: int = 0, mu: float = 0.8, tolerances: Tolerances = TOLERANCES,
                           feasibility_seconds: float = 300.0, template: Gait | None = None,
                           label: str = "slip-inspired") -> MultiDomainResult:
    """Solve (63) from ``start``: phase one :func:`restore_feasibility_broyden` (the constraints
    alone), then, if it found a feasible beta and ``max_iterations`` > 0, SLSQP on the cost (59)
    inside a box of the phase's parameter scales around it; SLSQP's end is kept only where it
    is feasible and cheaper.

    Args:
        system: ATRIAS's ``multi_domain`` cycle.
        reference: SLIP CoM samples (t [s], x [m], z [m]) of one step from touch-down (``ComTrajectory``).
        touchdown: The SLIP's touch-down angle alpha_TD [rad] (SC9).
        start: (gait, x^-), e.g. :func:`kinematic_start`, or a beta (n,) with ``template`` (a gait
            with the four outputs) to continue from an earlier run.
        epsilon: Controller gain [1/s]; mu: friction coefficient of SC7.
        max_iterations: SLSQP iterations after phase one (0: none).
        feasibility_seconds: Wall-clock budget of phase one [s].
        label: Prefix of the progress lines (on a terminal's stderr).
    """
    import time
    t_start = time.perf_counter()
    if isinstance(start, np.ndarray):
        if template is None:
            raise HzdError("a beta start needs the template gait it was built on")
        problem = SlipInspiredProblem(system, reference, touchdown, template, epsilon=epsilon, mu=mu,
                                      tolerances=tolerances)
        beta0 = np.asarray(start, dtype=float)
    else:
        gait0, x0 = start
        problem = SlipInspiredProblem(system, reference, touchdown, gait0, epsilon=epsilon, mu=mu,
                                      tolerances=tolerances)
        beta0 = problem.beta(gait0, x0)
    phase = feasibility_rounds(problem, beta0, max_seconds=feasibility_seconds, label=label)
    beta, iterations = phase.x, phase.iterations
    message = (f"phase one {'feasible' if phase.feasible else 'NOT feasible'} (constraint violation "
               f"{phase.violation:.2e}) after {phase.iterations} steps, {phase.jacobians} Jacobians")
    if phase.feasible and max_iterations > 0:
        bounds = list(zip(beta - phase.scale, beta + phase.scale))
        jacobians = DifferenceJacobians(problem, FD_STEP)
        sol, _ = solve_slsqp(problem, beta, label=label, max_iterations=max_iterations,
                             cost_gradient=problem.cost_gradient, ftol=1e-9, jacobians=jacobians, bounds=bounds)
        iterations += int(sol.nit)
        ev = problem.evaluate(sol.x)
        better = (ev.gait is not None and float(np.max(np.abs(ev.eq))) <= 1e-7 and float(np.min(ev.ineq)) >= 0.0
                  and ev.cost < problem.evaluate(beta).cost)
        if better:
            beta = sol.x
        message += f"; SLSQP {sol.nit} iterations: {sol.message} ({'kept' if better else 'not kept'})"
    return result_at(problem, beta, phase.feasible, message, iterations, time.perf_counter() - t_start)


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
