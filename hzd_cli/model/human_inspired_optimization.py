"""The human-inspired optimization (HIO) of Zhao Appendix A for a three-domain footed biped.

The cycle is v+ (post-impact: stance heel and trailing toe down, over-actuated) ->
v^i (intermediate: stance foot flat, fully actuated) -> v- (pre-impact: stance toe only,
under-actuated) -> heel strike, relabel (Zhao Fig. 3, Ex. 3). One ECWF parameter set
alpha serves the whole step; beta extends it by

* p0 = y_sa(theta+), the hip position at the beginning of the step (the offset of tau,
  (28)), so that every point below can be built before the step's impact is known, and
  tied to it by the equality "tau offset";
* alpha_phip^{v^i} = xi_1 at the end of v^i (Appendix A).

* alpha_phip^{v+} = xi_1 at the end of v+ (Appendix A), whose point of PZ_{v+} (trailing toe
  where the impact put it) the equality "stance toe on the ground" puts on the guard.

With them:

* (RC1) the heel's normal force vanishes at (v(beta_vi), v_dot(beta_vi)) = (Psi, Phi) of (43);
* (56) the under-actuated domain v- runs from there on its zero dynamics to the heel strike
  phi(beta) at xi_1 = alpha_phip^{v-} (a third extra parameter), integrated in closed form
  (:mod:`hzd_cli.model.pivot_zero_dynamics`: one unactuated degree of freedom about the
  toe, so the angular momentum about it is a quadrature in tau); the equality "heel on the
  ground" puts phi(beta) on the guard and the clearance keeps the heel up before it; the
  domain must complete (L^2/2 stays positive);
  (RC2), (RC3): y2_{v+} and its rate vanish after the impact; (RC4): the heel descends;
* (RC5) the outputs v^i adds to those of v+ vanish at the toe strike, (RC6) the minor
  impact changes the output rates of v^i by less than sigma, (RC7) the toe descends;
* (RC8) |u| within the actuators' bounds, (RC9-10) swing toe and heel above the quadratic
  h_quad = 4 h_max s (1 - s) over the swing (s: fraction of the swing's tau), (RC11) step
  length at the strike at least a minimum; and the admissibility of every domain (normal
  forces and impulses compressive, the trailing toe lifts at the toe strike).

Also imposed: at the heel lift the outputs v- adds to v^i (theta_sa) and their rates vanish,
so that v- starts on PZ_{v-} (the transition is smooth, Zhao "without further constraints":
that holds only then).

The cost is Cost_HD of (57) with the per-output weights of Ames (11). The v+ and v^i
points are on PZ with xi_2 = v_hip, the paper's assumption of a y1 row fast enough to
settle within v+; the simulated closed loop does not assume it, and its fixed point is
found by the stability stage.

Solver: a trust-region least-squares restoration of the constraints nearest the start
(:func:`~hzd_cli.model.multi_domain_gait.restore_feasibility`), then SLSQP on the cost,
both with forward-difference Jacobians spread over worker processes.

Status (measured, 2 cores): 47 parameters, 16 equality and 259 inequality rows; one
evaluation 36 ms, one Jacobian 1.05 s on 2 workers (``bench/bench_hio.py``). NOT yet solved:
``hzd optimize --subject data/subject11.csv --robot amber2 --max-iterations 80
--restore-evaluations 150`` (subject11's thigh + shank, 0.835 m, equal AMBER2's) ends after
130 s with the restoration stopped by its step tolerance (trust region collapsed) and SLSQP
not improving it; left: RC2 0.20 rad, RC5 0.098 rad, theta_sa at the heel lift 0.095, RC8 in
v- 0.07 of the bound. The double support of v+ keeps the trailing leg near full reach when
the stance toe strikes, where the v+ point's Newton starts to fail.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import HzdError, InfeasibleError
from hzd_cli.model.closed_loop import ClosedLoop
from hzd_cli.model.contact_dynamics import normal_index
from hzd_cli.model.controller import output_state
from hzd_cli.model.gait import Gait
from hzd_cli.model.human_outputs import HumanOutputs, gait_terms
from hzd_cli.model.hybrid_system import HybridSystem
from hzd_cli.model.multi_domain_gait import (DifferenceJacobians, MultiDomainResult, restore_feasibility,
                                             solve_slsqp, violation)
from hzd_cli.model.robot_kinematics import RobotKinematics
from hzd_cli.model.pivot_zero_dynamics import PivotZeroDynamics
from hzd_cli.model.surface_point import SurfaceConditions, SurfacePoints, velocity_output_value

#: Margin of strict inequalities [s, m, m/s, N, N s].
MARGIN = 1e-3
#: Fractions of a domain (in hip position or time) where path constraints are sampled.
FRACTIONS = {0: np.linspace(0.0, 1.0, 5), 1: np.linspace(0.0, 1.0, 7), 2: np.linspace(0.0, 1.0, 9)}
#: Constraint value where a point cannot be built (so that SLSQP backs off).
INFEASIBLE_VALUE = 1.0
#: Forward-difference step of the constraint Jacobians (relative to max(1, |beta_k|)).
FD_STEP = 1e-6
#: Half-widths of the box around the start (relative to |beta_k|, and absolute).
BOX_RELATIVE, BOX_ABSOLUTE = 0.5, 0.1


@dataclass(frozen=True)
class HIOSettings:
    """User constants of Appendix A.

    Attributes:
        sigma: Bound on the output-rate jump of the minor impact (RC6) [rad/s] (Zhao: 0.1).
        h_max: Peak of the clearance quadratic h_quad (RC9-10) [m].
        min_step_length: MIN_steplength of (RC11) [m].
        max_step_time: Upper bound on tau at the heel strike [s].
        torque_scale: Fraction of the actuators' bounds the gait may use (RC8).
        epsilon: Controller gain eps [1/s] of the closed loop the constraints evaluate.
    """

    sigma: float = 0.1
    h_max: float = 0.02
    min_step_length: float = 0.25
    max_step_time: float = 1.0
    torque_scale: float = 1.0
    epsilon: float = 20.0


@dataclass
class HIOEvaluation:
    """Everything the constraints of one beta need."""

    equalities: dict[str, np.ndarray]
    inequalities: dict[str, np.ndarray]
    x_minus: np.ndarray
    tau_end: float


class HIOProblem:
    """Zhao's (HIO) for a robot with the three-domain cycle v+ -> v^i -> v-.

    Args:
        system: The hybrid system (three domains: over-, fully and under-actuated).
        data: Human outputs of the subject (cost (57)).
        template: Gait fixing the velocity output, position outputs and their functions.
        settings: The user constants.
    """

    def __init__(self, system: HybridSystem, data: HumanOutputs, template: Gait,
                 settings: HIOSettings = HIOSettings()) -> None:
        kinds = [d.actuation for d in system.domains]
        if len(system) != 3 or kinds[2] != "under" or "under" in kinds[:2]:
            raise InfeasibleError(f"the HIO construction of Zhao Appendix A needs three domains, the last one "
                                  f"under-actuated; cycle '{system.variant}' has {', '.join(kinds)}",
                                  domain=system.domains[-1].name)
        self.system, self.data, self.settings = system, data, settings
        self.template = system.gait_for(template)
        self.robot = system.robot
        self.points = SurfacePoints(system)
        self.n_alpha = self.template.vector().size
        self.extra_names = ("p0 = y_sa(theta+) [m]", "alpha_phip^vi [m]", "alpha_phip^v- [m]", "alpha_phip^v+ [m]")
        self.pivot = PivotZeroDynamics(system, 2)
        self.names = (template.velocity_output,) + template.outputs
        self._guesses: dict[str, np.ndarray] = {}
        self._cache: OrderedDict[bytes, HIOEvaluation | None] = OrderedDict()
        self.evaluations = 0
        self.domain_names = [d.name for d in system.domains]
        self._shape: tuple[list[tuple[str, int]], list[tuple[str, int]]] | None = None

    # -- beta -----------------------------------------------------------------
    def gait(self, x: np.ndarray) -> Gait:
        return self.template.with_vector(x[:self.n_alpha]).with_tau_offset(float(x[self.n_alpha]))

    def start_vector(self, start: Gait, p0: float, fraction_vi: float, duration: float,
                     fraction_plus: float) -> np.ndarray:
        """beta from a gait, the hip offset and the human shares of the step before heel lift and foot flat."""
        return np.concatenate([start.vector(), [p0, p0 + start.v_hip * fraction_vi * duration,
                                                p0 + start.v_hip * duration,
                                                p0 + start.v_hip * fraction_plus * duration]])

    # -- cost (57) ------------------------------------------------------------
    def cost(self, x: np.ndarray) -> float:
        return self.data.cost(*gait_terms(self.gait(x)))

    def cost_gradient(self, x: np.ndarray) -> np.ndarray:
        fns, params = gait_terms(self.gait(x))
        parts = [self.data.cost_gradient(n, fns[n], params[n]) for n in self.names]
        return np.concatenate(parts + [np.zeros(x.size - self.n_alpha)])

    # -- the constructions ------------------------------------------------------
    def evaluate(self, x: np.ndarray) -> HIOEvaluation | None:
        """The constraint blocks at beta (None where a point cannot be built); memoized."""
        key = x.tobytes()
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        self.evaluations += 1
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise"):
                result = self._evaluate(x)
        except (HzdError, np.linalg.LinAlgError, ArithmeticError):
            result = None
        self._cache[key] = result
        if len(self._cache) > 8:
            self._cache.popitem(last=False)
        return result

    def _point(self, name: str, i: int, gait: Gait, p0: float, cond: SurfaceConditions,
               guess: np.ndarray | str) -> np.ndarray:
        """A point of PZ_i by Newton from ``guess`` (a configuration on the branch wanted: the
        neighbouring point of the step, so that e.g. the trailing knee keeps its sense), or,
        for a contact name, from the last solution (else the seed with that contact at the origin)."""
        if isinstance(guess, str):
            guess = self._guesses.get(name, self.points.seed(guess))
        x = self.points.point(i, gait, p0, cond, guess)
        self._guesses[name] = x[:self.robot.nq].copy()
        return x

    def _evaluate(self, x: np.ndarray) -> HIOEvaluation:
        gait, p0, p_vi = self.gait(x), float(x[self.n_alpha]), float(x[self.n_alpha + 1])
        s, n = self.settings, self.robot.nq
        loop = ClosedLoop(self.system, gait, s.epsilon)
        post, inter, pre = self.system.domains
        eq: dict[str, np.ndarray] = {}
        ineq: dict[str, np.ndarray] = {}
        # end of v^i: (Psi, Phi) of (43) at xi_1 = alpha_phip^vi, xi_2 = v_hip; (RC1)
        x_vi = self._point("vi", 1, gait, p0, SurfaceConditions(hip=p_vi, speed=gait.v_hip), inter.contacts[0])
        eq["(RC1) heel normal force at the end of v^i [N]"] = np.array([loop.guard(1, x_vi, p0, None) / 100.0])
        eq["heel lift on PZ of v-: outputs v- adds to v^i, and their rates"] = self._added_outputs(
            gait, p0, x_vi, 1, 2)
        # (56): v- on its zero dynamics to the heel strike (closed form, one unactuated DOF)
        x_lift = self._point("lift", 2, gait, p0, SurfaceConditions(hip=p_vi, speed=gait.v_hip), x_vi[:n])
        sweep = self.pivot.sweep(gait, p0, x_lift[:n], 1.0, float(x[self.n_alpha + 2]), FRACTIONS[2])
        x_minus = sweep.x_end
        eq["heel on the ground at the strike [m]"] = np.array([self.robot.point_position(x_minus[:n],
                                                                                        pre.spec.guard[1])[1]])
        ineq["v- completes: smallest L^2/2 along it, relative"] = np.array([sweep.zeta_min / sweep.zeta_start
                                                                            - MARGIN])
        q_plus, v_plus, impact = self.system.reset(2, x_minus[:n], x_minus[n:])
        kin_plus = RobotKinematics(self.robot, q_plus, v_plus)
        after = output_state(kin_plus, gait, gait.outputs_of(0), p0)
        eq["(RC2) y2 of v+ after the heel strike"] = np.array([y.value for y in after.y2])
        eq["(RC3) d y2 of v+ after the heel strike"] = np.array([y.rate for y in after.y2])
        eq["tau offset p0 = y_sa(theta+) [m]"] = np.array([velocity_output_value(self.robot, gait, q_plus) - p0])
        kin_minus = RobotKinematics(self.robot, x_minus[:n], x_minus[n:])
        ineq["(RC4) heel descends at the strike [m/s]"] = np.array([-kin_minus.point(pre.spec.guard[1])[1].rate
                                                                    - MARGIN])
        ineq["heel-strike impulses compressive [N s]"] = np.array([impact.normal_impulse(r) for r in impact.rows]) \
            - MARGIN
        strike = kin_minus.point(pre.spec.guard[1])[0].value
        stance = kin_minus.point(self.robot.description.contacts[pre.contacts[0]].point)[0].value
        ineq["(RC11) step length - MIN_steplength [m]"] = np.array([strike - stance - s.min_step_length])
        tau_end = sweep.tau_end
        ineq["tau at the strike <= max step time [s]"] = np.array([s.max_step_time - tau_end])
        # end of v+: PZ_{v+} at xi_1 = alpha_phip^v+, trailing toe where the impact put it; on the guard by an equality
        trailing = post.contacts[1]
        toe_x = kin_plus.point(self.robot.description.contacts[trailing].point)[0].value
        origin = kin_plus.point(self.robot.description.contacts[post.contacts[0]].point)[0].value
        cond_plus = SurfaceConditions(hip=float(x[self.n_alpha + 3]), speed=gait.v_hip,
                                      contact_x=((trailing, toe_x - origin),))
        x_p = self._point("plus", 0, gait, p0, cond_plus, q_plus)
        eq["stance toe on the ground at the toe strike [m]"] = np.array([self.robot.point_position(
            x_p[:n], post.spec.guard[1])[1]])
        kin_p = RobotKinematics(self.robot, x_p[:n], x_p[n:])
        hip_p = velocity_output_value(self.robot, gait, x_p[:n])
        hip_plus = velocity_output_value(self.robot, gait, q_plus)
        ineq["(RC7) stance toe descends at the toe strike [m/s]"] = np.array([-kin_p.point(post.spec.guard[1])[1].rate
                                                                              - MARGIN])
        ineq["domain order: v+ lasts [m]"] = np.array([hip_p - hip_plus - MARGIN])
        ineq["domain order: v^i lasts [m]"] = np.array([p_vi - hip_p - MARGIN])
        # minor impact: (RC5), (RC6), its impulses, the trailing toe lifts
        added = self._added_outputs(gait, p0, x_p, 0, 1)
        eq["(RC5) outputs of v^i not in v+ at the toe strike"] = added[:added.size // 2]    # positions only
        q_i, v_i, minor = self.system.reset(0, x_p[:n], x_p[n:])
        jump = output_state(RobotKinematics(self.robot, q_i, v_i), gait, gait.outputs_of(1), p0)
        rates = np.array([y.rate for y in jump.y2])
        ineq["(RC6) output-rate jump of the toe strike below sigma [rad/s]"] = np.concatenate([s.sigma - rates,
                                                                                             s.sigma + rates])
        ineq["toe-strike impulses compressive [N s]"] = np.array([minor.normal_impulse(r) for r in minor.rows])
        lift = RobotKinematics(self.robot, q_i, v_i).point(self.robot.description.contacts[trailing].point)[1].rate
        ineq["trailing toe lifts at the toe strike [m/s]"] = np.array([lift - MARGIN])
        # path constraints along the three domains
        paths = self._paths(gait, p0, (hip_plus, hip_p, p_vi), trailing, toe_x - origin, sweep.states,
                            (q_plus, x_p[:n]))
        tau_lift, swing = (hip_p - p0) / gait.v_hip, []
        for i, states in paths:
            ineq.update(self._path_constraints(loop, i, states, p0))
            if i > 0:
                swing.extend(states)
        ineq["(RC9-10) swing toe and heel above h_quad [m]"] = self._clearance(gait, swing, p0, tau_lift, tau_end)
        return HIOEvaluation(eq, ineq, x_minus, tau_end)

    def _added_outputs(self, gait: Gait, p0: float, x: np.ndarray, before: int, after: int) -> np.ndarray:
        """y2 and d y2 at x of the outputs domain ``after`` controls and domain ``before`` does not."""
        n = self.robot.nq
        state = output_state(RobotKinematics(self.robot, x[:n], x[n:]), gait, gait.outputs_of(after), p0)
        added = [k for k, name in enumerate(gait.outputs_of(after)) if name not in gait.outputs_of(before)]
        return np.array([state.y2[k].value for k in added] + [state.y2[k].rate for k in added])

    def _paths(self, gait, p0, hips, trailing, toe_x, pre, starts) -> list[tuple[int, list[np.ndarray]]]:
        """States along v+ and v^i on PZ (the reconstruction (43) at sampled xi_1, each Newton started
        from the previous point, the first from the domain's start) and along v- (its zero dynamics)."""
        hip_plus, hip_p, p_vi = hips
        out = []
        for i, (a, b), extra in ((0, (hip_plus, hip_p), ((trailing, toe_x),)), (1, (hip_p, p_vi), ())):
            states, guess = [], starts[i]
            for f in FRACTIONS[i][1:-1]:
                cond = SurfaceConditions(hip=a + f * (b - a), speed=gait.v_hip, contact_x=extra)
                states.append(self._point(f"path{i}_{f:.3f}", i, gait, p0, cond, guess))
                guess = states[-1][:self.robot.nq]
            out.append((i, states))
        out.append((2, list(pre[:-1])))
        return out

    def _path_constraints(self, loop: ClosedLoop, i: int, states: list[np.ndarray], p0: float) -> dict[str, np.ndarray]:
        """(RC8) torques within bounds and compressive normal forces of the held contacts."""
        domain = loop.system.domains[i]
        limits = domain.limits * self.settings.torque_scale
        torque, force = [], []
        guard_contact = domain.spec.guard[1] if domain.spec.guard[0] == "normal_force" else None
        for x in states:
            ev = loop.evaluate(i, x, p0, None)
            torque.append(np.concatenate([(limits - ev.u) / limits, (limits + ev.u) / limits]))
            for role in domain.contacts:
                if role != guard_contact:
                    rows = ev.dynamics.contact_rows[role]
                    force.append(ev.wrench[rows][normal_index(self.robot, role)] / 100.0)
        return {f"(RC8) torque within bounds in {domain.name} [fraction]": np.concatenate(torque),
                f"normal forces compressive in {domain.name} [100 N]": np.asarray(force)}

    def _clearance(self, gait: Gait, states: list[np.ndarray], p0: float, tau_lift: float,
                   tau_end: float) -> np.ndarray:
        """Heights of the swing toe and heel above h_quad at the swing's sampled states."""
        n, h = self.robot.nq, self.settings.h_max
        out = []
        for x in states:
            q = x[:n]
            tau = (velocity_output_value(self.robot, gait, q) - p0) / gait.v_hip
            sfrac = (tau - tau_lift) / max(tau_end - tau_lift, 1e-9)
            quad = 4.0 * h * sfrac * (1.0 - sfrac)
            for point in ("swing_toe", "swing_heel"):
                out.append(self.robot.point_position(q, point)[1] - quad)
        return np.asarray(out)

    # -- vectors for the solver -------------------------------------------------
    def _layout(self) -> tuple[list[tuple[str, int]], list[tuple[str, int]]]:
        if self._shape is None:
            raise InfeasibleError("the constraints could not be evaluated at the start",
                                  domain=self.domain_names[-1])
        return self._shape

    def equalities(self, x: np.ndarray) -> np.ndarray:
        ev = self.evaluate(x)
        if ev is None:
            return np.full(sum(k for _, k in self._layout()[0]), INFEASIBLE_VALUE)
        self._shape = self._shape or ([(k, v.size) for k, v in ev.equalities.items()],
                                      [(k, v.size) for k, v in ev.inequalities.items()])
        return np.concatenate(list(ev.equalities.values()))

    def inequalities(self, x: np.ndarray) -> np.ndarray:
        ev = self.evaluate(x)
        if ev is None:
            return np.full(sum(k for _, k in self._layout()[1]), -INFEASIBLE_VALUE)
        self._shape = self._shape or ([(k, v.size) for k, v in ev.equalities.items()],
                                      [(k, v.size) for k, v in ev.inequalities.items()])
        return np.concatenate(list(ev.inequalities.values()))

    def bounds(self, x0: np.ndarray) -> list[tuple[float, float]]:
        """A box around the start, BOX_RELATIVE |beta_k| + BOX_ABSOLUTE wide on each side: SLSQP's
        full steps on difference Jacobians otherwise leave the region where the robot walks at all."""
        d = BOX_RELATIVE * np.abs(x0) + BOX_ABSOLUTE
        return list(zip(x0 - d, x0 + d))

    def named(self, x: np.ndarray) -> tuple[dict[str, float], dict[str, float]]:
        """Largest |residual| of each equality and smallest margin of each inequality."""
        ev = self.evaluate(x)
        if ev is None:
            return {"a point of the construction exists": float("inf")}, {}
        return ({k: float(np.max(np.abs(v))) for k, v in ev.equalities.items()},
                {k: float(np.min(v)) for k, v in ev.inequalities.items() if v.size})

    # -- solve ------------------------------------------------------------------
    def solve(self, x0: np.ndarray, *, max_iterations: int = 100, tolerance: float = 1e-6, workers: int = 1,
              restore_evaluations: int = 60) -> MultiDomainResult:
        """Phase one (:func:`restore_feasibility`, the constraints nearest the start), then SLSQP on
        the cost (57) from there; difference Jacobians on ``workers`` processes. The result is the
        SLSQP point if feasible, else the restored one if feasible, else the less violated. A start
        where the construction fails is an error naming the domain."""
        if self.evaluate(x0) is None:
            raise InfeasibleError("the HIO construction fails at the start: no point of the zero dynamics surface "
                                  "or the under-actuated domain does not reach its guard",
                                  domain=self.domain_names[-1], hint="check the robot's guard_seed and the fit")
        self.equalities(x0)
        bounds = self.bounds(x0)
        with DifferenceJacobians(self, FD_STEP, workers) as jacobians:
            phase1, t1 = restore_feasibility(self, x0, jacobians, label="optimize (HIO)", bounds=bounds,
                                             max_evaluations=restore_evaluations)
            x1 = phase1.x if self.evaluate(phase1.x) is not None else x0
            sol, t2 = solve_slsqp(self, x1, label="optimize (HIO)", max_iterations=max_iterations,
                                  cost_gradient=self.cost_gradient, jacobians=jacobians, bounds=bounds)
        x2 = sol.x if self.evaluate(sol.x) is not None else x1
        feasible = [x for x in (x2, x1) if violation(self, x) <= tolerance]
        x = feasible[0] if feasible else min((x2, x1), key=lambda z: violation(self, z))
        eqs, ineqs = self.named(x)
        ev = self.evaluate(x)
        message = f"restoration: {phase1.message}; SLSQP: {sol.message}" + ("" if x is x2 else " (kept the restored "
                                                                                              "point)")
        result = MultiDomainResult(self.gait(x), ev.x_minus, dict(zip(self.extra_names, map(float, x[self.n_alpha:]))),
                                   self.cost(x), eqs, ineqs, False, message, int(sol.nit), self.evaluations, t1 + t2)
        result.success = bool(feasible) and not result.violated(tolerance)
        return result
