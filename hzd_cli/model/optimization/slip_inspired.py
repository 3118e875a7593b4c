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
(:meth:`Simulator.flow`; :data:`TOLERANCES` arm the strike guard once the swing foot has
risen :data:`CLEARANCE` above the ground, in the designed step and in the further steps of
the periodicity rows alike):

* equalities: SC1 guard height at x^-; SC3 y2 and SC4 dy2 of double support at the
  post-impact state (4 + 4); SC9 touch-down angle = alpha_TD; **periodicity over
  ``steps`` steps** (:data:`STEPS`): z_k - z_{k-1} = 0 for k = 1..steps, where z =
  (theta_z, theta_z_dot) (4 + 5, the rates weighted by :data:`RATE_WEIGHT`), z_0 is beta's
  and z_k the state at the end of the k-th step of the closed loop from x^-; and **SC7 at
  lift-off**: the trailing foot's tangential force / m g = 0 where its normal force reaches
  0 (the double-support guard). Zhao leaves periodicity to a posterior Poincare check, but
  SC1-SC9 alone do not make beta a gait: the step that starts at Delta(x^-) need not end at
  x^- (measured: at a solution of SC1-SC9 alone the step ended 0.18 rad and 5.1 rad/s away
  and Newton on the Poincare map diverged from there). With it, x^- is a fixed point of the
  Poincare map restricted to PZ (and, PZ being invariant by SC3/SC4, of the full map). At a
  fixed point the rows of steps 2.. vanish with those of step 1; away from it they make
  the solver converge (see Solver). SC7 at lift-off
  is the limit of the friction cone |F_x| <= mu F_z at the guard; without it the released
  tangential force makes the inputs jump at lift-off (measured at the kinematic start:
  F_x = -0.71 m g, input jumps up to 20 N m, swing-foot acceleration -148 m/s^2) and the
  foot dips below the ground (1 mm) before it rises (a strike guard armed at once would end
  single support at lift-off or not by the rounding of the foot's height there);
* inequalities (margins, >= 0 where satisfied; forces divided by the weight m g, SC5-SC7
  with a margin of :data:`FORCE_MARGIN`): SC2
  transversality (-dh/dt at x^-); SC5 trailing-foot normal force in double support (not at
  its guard, where it vanishes); SC6 stance normal force in single support and (needed for
  admissibility) in double support; SC7 friction mu F_z -+ F_x of every held foot; SC8
  swing-foot height inside single support [m x 10], also at :data:`EARLY_FRACTIONS` just
  after lift-off [mm] (the foot must rise, not dip); plus the trailing foot's impulse at the
  impact as :class:`Simulator` checks it (``compressive_margin``, in :data:`IMPULSE_UNIT`; the
  plastic impact holds it: it must push),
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

Solver (:func:`optimize_slip_inspired`): Levenberg-Marquardt on the constraints
(:func:`hzd_cli.model.optimization.multi_domain.restore_feasibility`), first on SC1-SC9 alone
from the start, then with the periodicity rows, then optionally the cost (59) on the constraints
(a composite-step SQP) and the constraints again, with :data:`REFRESH` accepted steps per
difference Jacobian (Broyden updates in between). Forward differences need
FD_STEP = 1e-7: the stiff, lightly damped springs (swing-leg mode ~120 rad/s, body bounce
~27 rad/s) make the end state of a step strongly curved in the knee constants and in
theta_z_dot^-.

Why periodicity over several steps (measured on the model without spring damping, eps = 100):
the step map restricted to PZ had, at the solutions found, a real eigenvalue near 1 (0.988)
and a complex pair of magnitude 1.37 (the swing leg's link rates against its motors). With
the rows of one step, the solver traded SC3, SC9 and periodicity along near-null directions
of (DP - I) (its smallest singular value 6.6e-5): 300 s of Levenberg-Marquardt from a
solution of SC1-SC9 left 3.5e-2. Over four steps an offset in the pair's directions grows by
1.37^k and the rows tell them apart. With the springs' damping (robots/atrias/README.md) the
step map contracts more and one step's rows already meet the four steps' at the solution.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.interpolate import CubicSpline

from hzd_cli.errors import HzdError
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.dynamics.contact_dynamics import normal_index
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.multi_domain import (
    MultiDomainResult,
    restore_feasibility,
    violation,
)
from hzd_cli.model.outputs.function_fit import fit_function
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.walking_functions import walking_function
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Segment, Simulator, Tolerances
from hzd_cli.model.zero_dynamics.surface_point import (
    SurfaceConditions,
    SurfacePoints,
    velocity_output_value,
)

#: Position outputs of Zhao Ex. 10 (robots/atrias/robot.yaml ``outputs:``), in alpha's order.
OUTPUTS = ("theta_msl", "theta_mnsl", "theta_msk", "theta_mnsk")
#: The zero-dynamics coordinates theta_z^- and rates theta_z_dot^- (module docstring).
ZD_POSITIONS = ("base_pitch", "{stance}_thigh", "{stance}_shin", "{swing}_thigh")
ZD_RATES = ZD_POSITIONS + ("{swing}_shin",)
#: Fractions of each domain's duration where forces and heights are constrained (23 interior
#: points: the forces oscillate with the springs, ~120 rad/s, a 52 ms period; with 11 points a
#: 10-step simulation of a solution found the stance foot at |F_x|/F_z = 0.808 > mu between them).
FRACTIONS = np.linspace(0.0, 1.0, 25)[1:-1]
#: Extra early fractions of single support where the swing-foot height is constrained (SC8): the
#: foot must rise from lift-off, not dip first.
EARLY_FRACTIONS = np.array([0.005, 0.01, 0.02, 0.04])
#: Swing-foot height [m] above which the single-support guard (foot strike) is armed in the
#: problem's steps (:class:`Tolerances` ``clearance``): a foot that dips at lift-off and rises a
#: little runs on to its strike, and the dip shows in the early SC8 margins.
CLEARANCE = 0.003
#: Integration settings of the optimization's steps (measured: ~0.2 s per step at 1e-8).
TOLERANCES = Tolerances(rtol=1e-9, atol=1e-9, max_domain_time=1.5, clearance=CLEARANCE)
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
#: Weight [s] of the periodicity rows in rad/s against those in rad: about 1 / (the springs'
#: lowest frequency, ~20 rad/s).
RATE_WEIGHT = 0.05
#: Steps over which periodicity is asked (module docstring: one step's rows leave the solver
#: crawling, as the step map has an eigenvalue near 1).
STEPS = 4
#: Margin of the force and friction rows (SC5-SC7) [m g] (0.01 m g = 5.7 N): between the
#: samples a force may dip below its sampled values.
FORCE_MARGIN = 0.01
#: Accepted steps per difference Jacobian (Broyden updates in between, :mod:`hzd_cli.model.optimization.feasibility`).
#: Measured from the kinematic start (hzd optimize --robot atrias --from-scratch --max-iterations 0):
#: 5 converged in 321 s (37 Jacobians); 1 had not after 621 s (51 Jacobians, violation 2.9e-2).
REFRESH = 5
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
                 template: Gait, *, epsilon: float, mu: float, tolerances: Tolerances = TOLERANCES,
                 steps: int = STEPS) -> None:
        self.system, self.robot = system, system.robot
        self.t_ref, self.x_ref, self.z_ref = (np.asarray(a, dtype=float) for a in reference)
        self.touchdown = float(touchdown)
        self.template = system.gait_for(template.with_tau_offset(None))
        self.epsilon, self.mu, self.tol, self.steps = float(epsilon), float(mu), tolerances, int(steps)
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
              + ["SC9_touchdown_angle", "SC7_liftoff_tangential_force"])
        for k in range(1, self.steps + 1):
            eq += [f"periodic_q[{n}][step {k}]" for n in ZD_POSITIONS]
            eq += [f"periodic_v[{n}][step {k}]" for n in ZD_RATES]
        ineq = ["SC2_transversality", "impact_impulse_trailing_foot", "step_length", "double_support_time",
                "single_support_time"]
        for k in range(FRACTIONS.size):
            ineq += [f"SC5_trailing_normal_force[{k}]", f"SC6_stance_normal_force_ds[{k}]",
                     f"SC6_stance_normal_force[{k}]", f"SC8_swing_foot_height[{k}]"]
            ineq += [f"SC7_friction_{c}[{k}]" for c in ("ds_stance_fwd", "ds_stance_back", "ds_trailing_fwd",
                                                         "ds_trailing_back", "stance_fwd", "stance_back")]
        ineq += [f"SC8_swing_foot_height_early[{f:g}]" for f in EARLY_FRACTIONS]
        for end in ("start", "end"):
            for domain in ("ds", "ss"):
                ineq += [f"SC6_stance_normal_force_{domain}[{end}]", f"SC7_friction_{domain}_stance_fwd[{end}]",
                         f"SC7_friction_{domain}_stance_back[{end}]"]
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
        single = sim.flow(1, double.x[-1], float(double.t[-1]), gait.tau_offset, 0, record=True)
        eq = np.concatenate([[swing_z.value], [y.value for y in post.y2], [y.rate for y in post.y2],
                             [touchdown_angle(robot, x_minus[:n]) - self.touchdown, tangential],
                             self._periodicity(sim, single.x[-1], np.concatenate([qz, vz]))])
        ds = self._forces(loop, double, ("stance_foot", "swing_foot"))
        ss = self._forces(loop, single, ("stance_foot",))
        z_swing = np.array([robot.point_position(x[:n], "swing_ankle")[1] for x in single.x])
        heights = self._interp(single, z_swing)
        strike = robot.point_position(x_minus[:n], "swing_ankle")[0] - robot.point_position(x_minus[:n],
                                                                                              "stance_ankle")[0]
        ineq = [-swing_z.rate, impact.compressive_margin("stance_foot") / IMPULSE_UNIT, strike,
                double.t[-1] - double.t[0], single.t[-1] - single.t[0]]
        mu = self.mu
        for k in range(1, FRACTIONS.size + 1):
            (fx_s, fz_s), (fx_t, fz_t) = ds["stance_foot"][k], ds["swing_foot"][k]
            fx, fz = ss["stance_foot"][k]
            forces = [fz_t, fz_s, fz]
            cones = [mu * fz_s - fx_s, mu * fz_s + fx_s, mu * fz_t - fx_t, mu * fz_t + fx_t, mu * fz - fx, mu * fz + fx]
            ineq += [f - FORCE_MARGIN for f in forces] + [heights[k - 1] * 10.0] + [c - FORCE_MARGIN for c in cones]
        ineq += list(self._interp(single, z_swing, EARLY_FRACTIONS) * 1000.0)
        for k in (0, -1):           # the stance foot at both ends of each domain (the guards' instants)
            for fx, fz in (ds["stance_foot"][k], ss["stance_foot"][k]):
                ineq += [fz - FORCE_MARGIN, mu * fz - fx - FORCE_MARGIN, mu * fz + fx - FORCE_MARGIN]
        return eq, np.asarray(ineq, dtype=float), (double, single)

    def _periodicity(self, sim: Simulator, end: np.ndarray, z0: np.ndarray) -> np.ndarray:
        """Rows z_k - z_{k-1}, k = 1..steps (9 each; the rates times :data:`RATE_WEIGHT`), where
        z_0 = (theta_z^-, theta_z_dot^-) of beta, z_1 that of ``end`` (the end of the designed step,
        (2 nv,)) and z_2.. those of further steps of the closed loop (:meth:`Simulator.run`,
        admissibility unchecked: the designed step's constraints and ``hzd simulate`` check it)."""
        n = self.robot.nq
        if self.steps == 0:
            return np.zeros(0)
        ends = [end] + (sim.run(end, self.steps - 1, record=False, check=False).step_ends if self.steps > 1 else [])
        rows, weight = [], np.concatenate([np.ones(len(self.zd_q)), np.full(len(self.zd_v), RATE_WEIGHT)])
        for x in ends:
            z = np.concatenate([x[:n][self.zd_q], x[n:][self.zd_v]])
            rows.append((z - z0) * weight)
            z0 = z
        return np.concatenate(rows)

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
        """Contact role -> (F_x, F_z) / (m g) at the segment's start, :data:`FRACTIONS` of it and
        its end, (len + 2, 2)."""
        rec = {r: [] for r in roles}
        for x in seg.x:
            ev = loop.evaluate(seg.domain, x, seg.tau_start, None)
            for r in roles:
                f = ev.wrench[ev.dynamics.contact_rows[r]]
                rec[r].append((f[0], f[normal_index(self.robot, r)]))
        fractions = np.concatenate([[0.0], FRACTIONS, [1.0]])
        return {r: np.stack([self._interp(seg, np.array(v)[:, c] / self.weight, fractions) for c in (0, 1)], axis=1)
                for r, v in rec.items()}

    # -- solver interface ------------------------------------------------------
    def cost(self, beta: np.ndarray) -> float:
        """COST_SCALE Cost_SLIP (59)."""
        return COST_SCALE * self.slip_cost(beta)

    def cost_residuals(self, beta: np.ndarray) -> np.ndarray:
        """sqrt(COST_SCALE) (x^S - x_com, z^S - z_com) (2 K,): |r|^2 = COST_SCALE Cost_SLIP (59)."""
        gait, qz, _ = self.split(beta)
        com = self.com_curve(gait, float(qz[0]), self.t_ref)
        return math.sqrt(COST_SCALE) * np.concatenate([self.x_ref - com[:, 0], self.z_ref - com[:, 1]])

    def cost_residual_jacobian(self, beta: np.ndarray) -> np.ndarray:
        """d r / d beta (2 K, n) by forward differences: r depends on alpha and the pitch only."""
        r0, J = self.cost_residuals(beta), np.zeros((2 * self.t_ref.size, beta.size))
        for j in range(self.n_alpha + 1):
            e = np.zeros(beta.size)
            e[j] = 1e-7 * max(1.0, abs(beta[j]))
            J[:, j] = (self.cost_residuals(beta + e) - r0) / e[j]
        return J

    def equalities(self, beta: np.ndarray) -> np.ndarray:
        return self.evaluate(beta).eq

    def inequalities(self, beta: np.ndarray) -> np.ndarray:
        return self.evaluate(beta).ineq


def optimize_slip_inspired(system: HybridSystem, reference: tuple[np.ndarray, np.ndarray, np.ndarray],
                           touchdown: float, start: tuple[Gait, np.ndarray] | np.ndarray, *, epsilon: float = 100.0,
                           mu: float = 0.8, tolerances: Tolerances = TOLERANCES, steps: int = STEPS,
                           template: Gait | None = None, workers: int = 1, restore_evaluations: int = 150,
                           cost_evaluations: int = 0,
                           label: str = "slip-inspired") -> MultiDomainResult:
    """Solve (63) from ``start`` by Levenberg-Marquardt phases (:func:`restore_feasibility`,
    forward-difference Jacobians with :data:`FD_STEP` on ``workers`` processes):

    1. Zhao's constraint set SC1-SC9 alone (no periodicity rows): from the kinematic start
       further steps may not even be simulable;
    2. with periodicity over one step, then over ``steps`` steps (a scratch run: from a solution
       of SC1-SC9 alone, the 4-step rows stalled at a violation of 0.17);
    3. if ``cost_evaluations`` > 0: the cost (59) on the constraints (the composite-step SQP of
       :mod:`hzd_cli.model.optimization.constrained_least_squares`), then the constraints again; kept where they hold.

    Args:
        system: ATRIAS's ``multi_domain`` cycle.
        reference: SLIP CoM samples (t [s], x [m], z [m]) of one step from touch-down (``ComTrajectory``).
        touchdown: The SLIP's touch-down angle alpha_TD [rad] (SC9).
        start: (gait, x^-), e.g. :func:`kinematic_start`, or a beta (n,) with ``template`` (a gait
            with the four outputs) to continue from an earlier run.
        epsilon: Controller gain [1/s]; mu: friction coefficient of SC7.
        restore_evaluations: Evaluation limit of each constraint phase (a Jacobian counts one).
        label: Prefix of the progress lines (on a terminal's stderr).
    """
    t_start = time.perf_counter()
    gait0 = template if isinstance(start, np.ndarray) else start[0]
    if gait0 is None:
        raise HzdError("a beta start needs the template gait it was built on")
    problems = {k: SlipInspiredProblem(system, reference, touchdown, gait0, epsilon=epsilon, mu=mu,
                                       tolerances=tolerances, steps=k) for k in dict.fromkeys((0, 1, steps))}
    full = problems[steps]
    beta = np.asarray(start, dtype=float) if isinstance(start, np.ndarray) else full.beta(*start)
    common = dict(workers=workers, step=FD_STEP, tolerance=1e-8, refresh=REFRESH)
    phases = {}
    for k, problem in problems.items():
        name = "SC1-SC9" if k == 0 else f"periodic over {k} step{'s' if k > 1 else ''}"
        phases[name] = restore_feasibility(problem, beta, label=f"{label}, {name}", max_evaluations=restore_evaluations,
                                           **common)
        beta = phases[name].x
    if cost_evaluations > 0 and phases[name].success:
        phases["cost"] = restore_feasibility(full, beta, label=f"{label}, cost (59)", max_evaluations=cost_evaluations,
                                             objective=(full.cost_residuals, full.cost_residual_jacobian),
                                             **common)
        phases["constraints again"] = again = restore_feasibility(
            full, phases["cost"].x, label=f"{label}, constraints again", max_evaluations=restore_evaluations, **common)
        if again.success:
            beta = again.x
    feasible = violation(full, beta) <= 1e-8
    message = "; ".join(f"{name}: {p.message}" for name, p in phases.items())
    return result_at(full, beta, feasible, message, int(sum(p.njev for p in phases.values())),
                     time.perf_counter() - t_start, evaluations=sum(p.evaluations for p in problems.values()))


def result_at(problem: SlipInspiredProblem, beta: np.ndarray, converged: bool, message: str, iterations: int,
              seconds: float, tolerance: float = 1e-6, evaluations: int | None = None) -> MultiDomainResult:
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
    foot = problem.robot.point_position(ev.segments[0].x[0][:n], "stance_ankle")   # this step's stance foot
    step_com = np.array([center_of_mass(problem.robot, x[:n]) - foot for s in ev.segments for x in s.x])
    extras = {f"theta_z[{k}]": float(v) for k, v in zip(ZD_POSITIONS, qz)}
    extras.update({f"theta_z_dot[{k}]": float(v) for k, v in zip(ZD_RATES, vz)})
    feasible = max(eqs.values()) < tolerance and min(ineqs.values()) >= -tolerance
    curves = {"t": problem.t_ref, "com_x_robot": com[:, 0], "com_z_robot": com[:, 1], "com_x_slip": problem.x_ref,
              "com_z_slip": problem.z_ref, "step_t": step_t, "step_com_x": step_com[:, 0],
              "step_com_z": step_com[:, 1]}
    return MultiDomainResult(ev.gait, ev.x_minus, extras, ev.cost, eqs, ineqs, converged and feasible, message,
                             iterations, problem.evaluations if evaluations is None else evaluations, seconds, curves)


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
