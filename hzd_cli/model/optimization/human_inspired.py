"""The human-inspired optimization (HIO) of Zhao Appendix A for a three-domain footed biped.

The cycle is v+ (post-impact: stance heel and trailing toe down, over-actuated) ->
v^i (intermediate: stance foot flat, fully actuated) -> v- (pre-impact: stance toe only,
under-actuated) -> heel strike, relabel (Zhao Fig. 3, Ex. 3). One ECWF parameter set
alpha serves the whole step; beta extends it by

* p0 = y_sa(theta+), the hip position at the beginning of the step (the offset of tau, (28)),
  tied to the post-impact state by the equality "tau offset";
* alpha_phip^{v+}, alpha_phip^{v^i}: xi_1 at the ends of v+ and v^i (Appendix A);
* x^-, the state before the heel strike, by its coordinates and rates less those of the base
  position (the stance toe at the origin and at rest): as Zhao's theta_z^- of Appendix B (60).

Each evaluation follows one step from x^-:

* the heel strike (on the guard by the equality "heel on the ground"); (RC2), (RC3): y2_{v+}
  and its rate vanish after it; (RC4): the heel descends; (RC11) the step length;
* v+ to alpha_phip^{v+}, whose state the equality "stance toe on the ground" puts on the guard;
  (RC7) the toe descends; the minor impact (it also holds the trailing toe, which v^i
  releases); (RC5) the outputs v^i adds to those of v+ vanish; (RC6) the minor impact
  changes the output rates of v^i by less than sigma; the trailing toe accelerates upward;
* v^i to alpha_phip^{v^i}; (RC1) the heel's normal force vanishes there; theta_sa (the output
  v- adds) and its rate vanish there, so that v- starts on PZ_{v-};
* v- to the heel strike, which must be x^- again ("periodicity": the step is a periodic orbit
  of the closed loop, whose stability the Poincare map then decides; Zhao leaves this to the
  simulation);
* along the way: (RC8) |u| within the actuators' bounds, the normal forces and impulses
  compressive and the friction cones (Zhao (15)) (from the states the impacts leave to the
  domains' ends), (RC9-10) swing toe and
  heel above h_quad = 4 h_max s (1 - s) (s: fraction of the swing's tau).

Two ways to compute the domains' states (:attr:`HIOProblem.exact`):

* Zhao's construction: points of PZ_{v+}, PZ_{v^i} with xi_2 = v_hip ((41)-(43), the paper's
  assumption that the y1 row settles at once) and the zero dynamics of v- in closed form from
  its point of PZ_{v-} at the heel lift (:mod:`hzd_cli.model.zero_dynamics.pivot_zero_dynamics`);
* the closed loop: in v+ and v^i the outputs' transient from the impact in closed form
  (:mod:`hzd_cli.model.control.output_transient`: the IO linearization makes it linear), v- integrated.
  Measured on the mean subject: a gait meeting the constraints of the first (to 1e-9) fell at
  the second step of the simulation (the stance toe pulled with -112 N at the toe strike of
  step 2); the closed loop's transient at the heel lift (|y2| 1.3e-3 rad) had changed x^- by
  0.066 rad/s over one step. With the second the designed step is the simulated one.

The cost is Cost_HD of (57) with the per-output weights of Ames (11).

Solver (:meth:`HIOProblem.solve`): Levenberg-Marquardt phases on the constraints
(:mod:`hzd_cli.model.optimization.feasibility`), first of Zhao's construction in the linear parameters
from the human fit (robust where the closed loop would fall), then of the closed loop, then
the cost (57) on the constraints by a composite-step SQP
(:mod:`hzd_cli.model.optimization.constrained_least_squares`), then the constraints again;
forward-difference Jacobians over worker processes.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from scipy.optimize import OptimizeResult

from hzd_cli.errors import HzdError, InfeasibleError
from hzd_cli.model.control.human_inspired import output_state
from hzd_cli.model.control.output_transient import OutputTransient
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.multi_domain import (
    MultiDomainResult,
    restore_feasibility,
    violation,
)
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs, gait_terms
from hzd_cli.model.recent_values import recent_value
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.zero_dynamics.pivot_zero_dynamics import PivotZeroDynamics
from hzd_cli.model.zero_dynamics.surface_point import (
    SurfaceConditions,
    SurfacePoints,
    velocity_output_value,
)

#: Integration of the under-actuated domain inside the constraints (measured ~30 ms per domain).
TOLERANCES = Tolerances(rtol=1e-10, atol=1e-10, max_domain_time=2.0)
#: Margin of strict inequalities [s, m, m/s, N, N s].
MARGIN = 1e-3
#: Fraction of the torque bounds (RC8) kept free at the path samples: measured on AMBER2's gait, the
#: stance ankle's torque peaked between two of v-'s samples 0.13 % above the larger.
TORQUE_MARGIN = 0.01
#: Fractions of a domain (in hip position or time) where path constraints are sampled.
FRACTIONS = {0: np.linspace(0.0, 1.0, 7), 1: np.linspace(0.0, 1.0, 25), 2: np.linspace(0.0, 1.0, 13)}
#: Normal force kept at the path samples [100 N]. Measured on AMBER2's gait: the stance toe's force
#: in v^i has a minimum of curvature ~3.4e4 N/s^2, so that it dipped to -1.7 N between 7 samples and
#: to -0.7 N between 13 with this margin; between 25 the dip below the samples is ~0.7 N.
FORCE_MARGIN = 0.05
#: Constraint value where a point cannot be built (so that the solvers back off).
INFEASIBLE_VALUE = 1.0
#: Forward-difference step of the constraint Jacobians (relative to max(1, |beta_k|)).
FD_STEP = 1e-6
#: Accepted steps per difference Jacobian (Broyden updates in between, :mod:`hzd_cli.model.optimization.feasibility`).
#: Measured (hzd optimize --robot amber2 --subject data/subject11.csv --epsilon 10 --start
#: robots/amber2/gait_subject_mean.yaml), with the quadratic-penalty cost phase of before: 5 converged in
#: 489 s of solving (110 Jacobians) to a stable gait (max |lambda| 0.102); 1 took 634 s (169 Jacobians).
REFRESH = 5
#: Default evaluation limit of the cost phase (a Jacobian counts one; about 4.6 per Jacobian).
#: Measured (hzd optimize --robot amber2 --subject data/subject11.csv --epsilon 10, from the shipped
#: gait): 4 min 17 s wall, 53 Jacobians, cost (57) 28.75 -> 9.54, a stable gait (max |lambda| 0.118);
#: in an earlier run after 18 Jacobians (about 100 evaluations) the cost was 14.3. The quadratic
#: penalty phase of before reached 11.36 in 8 min 13 s.
COST_EVALUATIONS = 300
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
    h_max: float = 0.01
    min_step_length: float = 0.2
    max_step_time: float = 1.0
    torque_scale: float = 1.0
    epsilon: float = 20.0


@dataclass
class HIOEvaluation:
    """Everything the constraints of one beta need."""

    equalities: dict[str, np.ndarray]
    inequalities: dict[str, np.ndarray]
    x_minus: np.ndarray
    states: dict[str, np.ndarray]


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
        coords = self.robot.coordinates
        #: Coordinates of x^- the parameters hold (all but the base position, which the stance toe fixes).
        self.reduced = np.array([k for k, c in enumerate(coords) if c not in ("base_x", "base_z")])
        self.extra_names = ("p0 = y_sa(theta+) [m]", "alpha_phip^vi [m]", "alpha_phip^v+ [m]",
                            *[f"x^- {coords[k]}" for k in self.reduced], *[f"x^- {coords[k]}_dot" for k in self.reduced])
        self.pivot = PivotZeroDynamics(system, 2)
        self.names = (template.velocity_output,) + template.outputs
        self._guesses: dict[str, np.ndarray] = {}
        self._cache: OrderedDict[bytes, HIOEvaluation | None] = OrderedDict()
        self.evaluations = 0
        self.domain_names = [d.name for d in system.domains]
        self._shape: tuple[list[tuple[str, int]], list[tuple[str, int]]] | None = None
        self._exact = True

    @property
    def exact(self) -> bool:
        """True: the closed loop's states (transients in closed form, v- integrated); False: Zhao's
        construction (points of PZ with xi_2 = v_hip, the zero dynamics of v- in closed form)."""
        return self._exact

    @exact.setter
    def exact(self, value: bool) -> None:
        if bool(value) != self._exact:
            self._exact = bool(value)
            self._cache.clear()

    # -- beta -----------------------------------------------------------------
    def gait(self, x: np.ndarray) -> Gait:
        return self.template.with_vector(x[:self.n_alpha]).with_tau_offset(float(x[self.n_alpha]))

    def state_minus(self, z: np.ndarray) -> np.ndarray:
        """x^- (2 nv,) from its reduced coordinates and rates z (2 k,): the stance toe at the origin and at rest."""
        robot, k = self.robot, self.reduced.size
        q, v = np.zeros(robot.nq), np.zeros(robot.nv)
        q[self.reduced], v[self.reduced] = z[:k], z[k:]
        toe = robot.description.contacts[self.system.domains[2].contacts[0]].point
        x0, z0 = robot.point_position(q, toe)
        q[robot.coordinate_index("base_x")] -= x0
        q[robot.coordinate_index("base_z")] -= z0
        J, _, _, _ = contact_constraints(RobotKinematics(robot, q, v), self.system.domains[2].contacts)
        base = [robot.coordinate_index("base_x"), robot.coordinate_index("base_z")]
        v[base] = np.linalg.solve(J[:, base], -J[:, self.reduced] @ v[self.reduced])
        return np.concatenate([q, v])

    def reduced_state(self, x: np.ndarray) -> np.ndarray:
        """z (2 k,) of a state (2 nv,)."""
        return np.concatenate([x[:self.robot.nq][self.reduced], x[self.robot.nq:][self.reduced]])

    def start_vector(self, start: Gait, p0: float, fraction_vi: float, duration: float,
                     fraction_plus: float) -> np.ndarray:
        """beta from a gait, the hip offset and the human shares of the step before heel lift and foot flat;
        x^- from Zhao's construction: the point of PZ_v- at the heel lift (alpha_phip^vi) swept on the
        zero dynamics of v- to the human step's end (raises InfeasibleError naming the domain)."""
        p_vi = p0 + start.v_hip * fraction_vi * duration
        sweep = self._zero_dynamics_sweep(start.with_tau_offset(p0), p0, p_vi, p0 + start.v_hip * duration)
        return np.concatenate([start.vector(), [p0, p_vi, p0 + start.v_hip * fraction_plus * duration],
                               self.reduced_state(sweep[-1])])

    def start_from_gait(self, gait: Gait, x_minus: np.ndarray) -> np.ndarray:
        """beta from a multi-domain gait of this cycle (a warm start, e.g. a previous solution): its
        alpha, tau offset and x^-, and the hip positions at the ends of v+ and v^i read off one
        simulated step of its closed loop from x^- (on the last guard)."""
        if set(gait.outputs) != set(self.template.outputs) or gait.tau_offset is None:
            raise InfeasibleError(f"the start gait's outputs ({', '.join(gait.outputs)}) and tau offset do not match "
                                  f"the cycle's ({', '.join(self.template.outputs)})", domain=self.domain_names[0])
        ordered = Gait(gait.velocity_output, gait.v_hip, self.template.outputs,
                       {n: gait.functions[n] for n in self.template.outputs},
                       {n: gait.params[n] for n in self.template.outputs})
        loop = ClosedLoop(self.system, ordered.with_tau_offset(gait.tau_offset), self.settings.epsilon)
        step = Simulator(loop, TOLERANCES).run(np.asarray(x_minus, float), 1, record=False, check=False)
        hips = [velocity_output_value(self.robot, ordered, seg.x[-1][:self.robot.nq]) for seg in step.segments[:2]]
        return np.concatenate([ordered.vector(), [gait.tau_offset, hips[1], hips[0]],
                               self.reduced_state(np.asarray(x_minus, float))])

    # -- cost (57) ------------------------------------------------------------
    def cost(self, x: np.ndarray) -> float:
        return self.data.cost(*gait_terms(self.gait(x)))

    def cost_gradient(self, x: np.ndarray) -> np.ndarray:
        fns, params = gait_terms(self.gait(x))
        parts = [self.data.cost_gradient(n, fns[n], params[n]) for n in self.names]
        return np.concatenate(parts + [np.zeros(x.size - self.n_alpha)])

    def cost_residuals(self, x: np.ndarray) -> np.ndarray:
        """Cost (57) as a sum of squares (its rows, shape (n_outputs K,))."""
        return self.data.residuals(*gait_terms(self.gait(x)))

    def cost_residual_jacobian(self, x: np.ndarray) -> np.ndarray:
        """d cost_residuals / d beta, shape (n_outputs K, n_beta) (zero in the extra parameters)."""
        J = self.data.residual_jacobian(*gait_terms(self.gait(x)))
        return np.hstack([J, np.zeros((J.shape[0], x.size - self.n_alpha))])

    # -- the constructions ------------------------------------------------------
    def warm_starts(self) -> dict[str, dict[str, np.ndarray]]:
        """The configurations the Newton solves of the next evaluation start from (copies)."""
        return {"points": {k: v.copy() for k, v in self._guesses.items()},
                "pivot": {k: v.copy() for k, v in self.pivot.guesses.items()}}

    def set_warm_starts(self, state: dict[str, dict[str, np.ndarray]]) -> None:
        """Start the next evaluation's Newton solves from ``state`` (of :meth:`warm_starts`)."""
        self._guesses = {k: v.copy() for k, v in state["points"].items()}
        self.pivot.guesses = {k: v.copy() for k, v in state["pivot"].items()}

    def evaluate(self, x: np.ndarray) -> HIOEvaluation | None:
        """The constraint blocks at beta (None where a point cannot be built); memoized."""
        return recent_value(self._cache, x.tobytes(), lambda: self._counted_evaluation(x), 8)

    def _counted_evaluation(self, x: np.ndarray) -> HIOEvaluation | None:
        """:meth:`_evaluate`, counted, with None where a point cannot be built."""
        self.evaluations += 1
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise"):
                return self._evaluate(x)
        except (HzdError, np.linalg.LinAlgError, ArithmeticError):
            return None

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
        gait, p0 = self.gait(x), float(x[self.n_alpha])
        p_vi, p_plus = float(x[self.n_alpha + 1]), float(x[self.n_alpha + 2])
        s, n = self.settings, self.robot.nq
        loop = ClosedLoop(self.system, gait, s.epsilon)
        post, inter, pre = self.system.domains
        eq: dict[str, np.ndarray] = {}
        ineq: dict[str, np.ndarray] = {}
        # x^-; in Zhao's construction the end of v-'s zero dynamics at x^-'s hip position, so that
        # x^- enters only by it and the periodicity
        x_minus = self.state_minus(x[self.n_alpha + 3:])
        sweep = None if self._exact else self._zero_dynamics_sweep(
            gait, p0, p_vi, velocity_output_value(self.robot, gait, x_minus[:n]))
        x_minus = x_minus if sweep is None else sweep[-1]
        q_plus, v_plus, kin_plus, after, hip_plus, tau_end = self._heel_strike(x_minus, gait, p0, eq, ineq)
        # end of v+: the closed loop's state at xi_1 = alpha_phip^v+ (its outputs' transient from the
        # impact, :mod:`output_transient`), trailing toe where the impact put it; on the guard by an equality
        trailing = post.contacts[1]
        toe_x = kin_plus.point(self.robot.description.contacts[trailing].point)[0].value
        origin = kin_plus.point(self.robot.description.contacts[post.contacts[0]].point)[0].value
        transient_plus = self._transient(loop, 0, gait, after, hip_plus)
        extra_plus = ((trailing, toe_x - origin),)
        x_p = self._point("plus", 0, gait, p0, self._transient_conditions(transient_plus, p_plus, extra_plus,
                                                                          post.name), q_plus)
        eq["stance toe on the ground at the toe strike [m]"] = np.array([self.robot.point_position(
            x_p[:n], post.spec.guard[1])[1]])
        kin_p = RobotKinematics(self.robot, x_p[:n], x_p[n:])
        hip_p = velocity_output_value(self.robot, gait, x_p[:n])
        ineq["(RC7) stance toe descends at the toe strike [m/s]"] = np.array([-kin_p.point(post.spec.guard[1])[1].rate
                                                                              - MARGIN])
        ineq["domain order: v+ lasts [m]"] = np.array([hip_p - hip_plus - MARGIN])
        ineq["domain order: v^i lasts [m]"] = np.array([p_vi - hip_p - MARGIN])
        # minor impact: (RC5), (RC6), its impulses, the trailing toe lifts
        added = self._added_outputs(gait, p0, x_p, 0, 1)
        eq["(RC5) outputs of v^i not in v+ at the toe strike"] = added[:added.size // 2]    # positions only
        q_i, v_i, minor = self.system.reset(0, x_p[:n], x_p[n:])
        start_vi = loop.evaluate(1, np.concatenate([q_i, v_i]), p0, None)
        rates = np.array([y.rate for y in start_vi.outputs.y2])
        ineq["(RC6) output-rate jump of the toe strike below sigma [rad/s]"] = np.concatenate([s.sigma - rates,
                                                                                             s.sigma + rates])
        ineq["toe-strike impulses compressive [N s]"] = np.array([minor.compressive_margin(r) for r in minor.rows])
        toe_z = start_vi.kinematics.point(self.robot.description.contacts[trailing].point)[1]
        lift = float(toe_z.J @ start_vi.xdot[self.robot.nv:] + toe_z.drift)
        ineq["trailing toe lifts after the toe strike: its upward acceleration [m/s^2]"] = np.array([lift - MARGIN])
        # end of v^i: the closed loop's state at xi_1 = alpha_phip^vi; (RC1), and theta_sa on PZ_v- there
        transient_vi = self._transient(loop, 1, gait, start_vi.outputs, hip_p)
        guess = self._guesses.get("vi_end", q_i)
        x_vi = self._point("vi_end", 1, gait, p0, self._transient_conditions(transient_vi, p_vi, (), inter.name), guess)
        eq["(RC1) heel normal force at the end of v^i [N]"] = np.array([loop.guard(1, x_vi, p0, None) / 100.0])
        eq["heel lift on PZ of v-: outputs v- adds to v^i, and their rates"] = self._added_outputs(
            gait, p0, x_vi, 1, 2)
        # (56): v- from there to the heel strike, which must be x^-
        pre_states = sweep if sweep is not None else list(Simulator(loop, TOLERANCES).flow(
            2, x_vi, 0.0, p0, 0, record=True, fractions=FRACTIONS[2]).x)
        eq["periodicity: the step ends at x^- (coordinates [rad], rates [rad/s])"] = (
            self.reduced_state(pre_states[-1]) - x[self.n_alpha + 3:])
        # path constraints along the three domains: the closed loop's states (v+, v^i in closed form,
        # v- integrated), from the states the impacts leave to the domains' ends before their guards
        paths = self._paths(gait, p0, ((hip_plus, hip_p, transient_plus, extra_plus),
                                       (hip_p, p_vi, transient_vi, ())), (q_plus, x_p[:n]))
        paths[0] = [np.concatenate([q_plus, v_plus])] + paths[0] + [x_p]
        paths[1] = [np.concatenate([q_i, v_i])] + paths[1] + [x_vi]
        paths.append(pre_states)
        tau_lift = (hip_p - p0) / gait.v_hip
        for i, states in enumerate(paths):
            ineq.update(self._path_constraints(loop, i, states, p0))
        swing = paths[1][1:] + pre_states[1:-1]          # the heel lift included: mid-swing
        ineq["(RC9-10) swing toe and heel above h_quad [m]"] = self._clearance(gait, swing, p0, tau_lift, tau_end)
        return HIOEvaluation(eq, ineq, x_minus, {"end of v+": x_p, "end of v^i": x_vi,
                                                          "end of v-": pre_states[-1]})

    def _heel_strike(self, x_minus: np.ndarray, gait: Gait, p0: float, eq: dict[str, np.ndarray],
                     ineq: dict[str, np.ndarray]):
        """The heel strike from x^- (on the guard by an equality) and its constraints. Returns
        (q+, v+), their kinematics, the outputs of v+ there, xi_1 there and tau at the strike."""
        s, n, pre = self.settings, self.robot.nq, self.system.domains[2]
        kin_minus = RobotKinematics(self.robot, x_minus[:n], x_minus[n:])
        eq["heel on the ground at the strike [m]"] = np.array([kin_minus.point(pre.spec.guard[1])[1].value])
        q_plus, v_plus, impact = self.system.reset(2, x_minus[:n], x_minus[n:])
        kin_plus = RobotKinematics(self.robot, q_plus, v_plus)
        after = output_state(kin_plus, gait, gait.outputs_of(0), p0)
        hip_plus = velocity_output_value(self.robot, gait, q_plus)
        eq["(RC2) y2 of v+ after the heel strike"] = np.array([y.value for y in after.y2])
        eq["(RC3) d y2 of v+ after the heel strike"] = np.array([y.rate for y in after.y2])
        eq["tau offset p0 = y_sa(theta+) [m]"] = np.array([hip_plus - p0])
        ineq["(RC4) heel descends at the strike [m/s]"] = np.array([-kin_minus.point(pre.spec.guard[1])[1].rate
                                                                    - MARGIN])
        ineq["heel-strike impulses compressive [N s]"] = np.array([impact.compressive_margin(r) for r in impact.rows])
        strike = kin_minus.point(pre.spec.guard[1])[0].value
        stance = kin_minus.point(self.robot.description.contacts[pre.contacts[0]].point)[0].value
        ineq["(RC11) step length - MIN_steplength [m]"] = np.array([strike - stance - s.min_step_length])
        tau_end = (velocity_output_value(self.robot, gait, x_minus[:n]) - p0) / gait.v_hip
        ineq["tau at the strike <= max step time [s]"] = np.array([s.max_step_time - tau_end])
        return q_plus, v_plus, kin_plus, after, hip_plus, tau_end

    def _zero_dynamics_sweep(self, gait: Gait, p0: float, p_vi: float, hip_end: float) -> list[np.ndarray]:
        """Zhao's construction of v-: states at FRACTIONS[2] of it on its zero dynamics, in closed form,
        from its point of PZ_v- at xi_1 = alpha_phip^vi, xi_2 = v_hip to xi_1 = hip_end (the last is
        on no guard by itself); InfeasibleError naming the domain if they stop before."""
        n = self.robot.nq
        cond = SurfaceConditions(hip=p_vi, speed=gait.v_hip)
        x_pz = self._point("vi", 1, gait, p0, cond, self.system.domains[1].contacts[0])
        x_lift = self._point("lift", 2, gait, p0, cond, x_pz[:n])
        sweep = self.pivot.sweep(gait, p0, x_lift[:n], 1.0, hip_end, FRACTIONS[2])
        if sweep.zeta_min <= 0.0:
            raise InfeasibleError("the zero dynamics of v- stop before the heel strike", domain=self.domain_names[2])
        return list(sweep.states)

    def _added_outputs(self, gait: Gait, p0: float, x: np.ndarray, before: int, after: int) -> np.ndarray:
        """y2 and d y2 at x of the outputs domain ``after`` controls and domain ``before`` does not."""
        n = self.robot.nq
        state = output_state(RobotKinematics(self.robot, x[:n], x[n:]), gait, gait.outputs_of(after), p0)
        added = [k for k, name in enumerate(gait.outputs_of(after)) if name not in gait.outputs_of(before)]
        return np.array([state.y2[k].value for k in added] + [state.y2[k].rate for k in added])

    def _transient(self, loop: ClosedLoop, i: int, gait: Gait, entry, hip: float) -> OutputTransient:
        """The outputs' closed-form evolution in fully or over-actuated domain i from its entry state
        (``entry``: its OutputState, whose xi_1 is ``hip``)."""
        controller = loop.controllers[i]
        return OutputTransient(hip, float(entry.velocity.rate - gait.v_hip), np.array([y.value for y in entry.y2]),
                               np.array([y.rate for y in entry.y2]), gait.v_hip, controller.y1_gain,
                               controller.epsilon)

    def _transient_conditions(self, transient: OutputTransient, hip: float, contact_x, domain: str
                              ) -> SurfaceConditions:
        """The conditions of the state the closed loop reaches at xi_1 = hip."""
        if not self._exact:
            return SurfaceConditions(hip=hip, speed=transient.v_hip, contact_x=contact_x)
        t = transient.time_at_hip(hip, domain)
        y2, dy2 = transient.outputs_at(t)
        return SurfaceConditions(hip=hip, speed=transient.speed_at(t), contact_x=contact_x, y2=tuple(y2),
                                 dy2=tuple(dy2))

    def _paths(self, gait, p0, domains, starts) -> list[list[np.ndarray]]:
        """Interior states along v+ and v^i: the closed loop's at sampled xi_1 between each domain's
        ends, each Newton started from the previous point, the first from the domain's start."""
        out = []
        for i, (a, b, transient, extra) in enumerate(domains):
            states, guess = [], starts[i]
            for f in FRACTIONS[i][1:-1]:
                cond = self._transient_conditions(transient, a + f * (b - a), extra, self.domain_names[i])
                states.append(self._point(f"path{i}_{f:.3f}", i, gait, p0, cond, guess))
                guess = states[-1][:self.robot.nq]
            out.append(states)
        return out

    def _path_constraints(self, loop: ClosedLoop, i: int, states: list[np.ndarray], p0: float) -> dict[str, np.ndarray]:
        """(RC8) torques within bounds and compressive normal forces of the held contacts at the
        states of domain i; and the guard not reached before the last state (its height or its
        contact's normal force positive), so that the simulated domain does not end early."""
        domain = loop.system.domains[i]
        limits = domain.limits * self.settings.torque_scale
        torque, force, guard, friction = [], [], [], []
        kind, target = domain.spec.guard
        for k, x in enumerate(states):
            ev = loop.evaluate(i, x, p0, None)
            torque.append(np.concatenate([(limits - ev.u) / limits, (limits + ev.u) / limits]) - TORQUE_MARGIN)
            for role in domain.contacts:
                components = CONTACT_TYPES[self.robot.description.contacts[role].type]
                wrench = ev.wrench[ev.dynamics.contact_rows[role]]
                normal = wrench[components.index("z")]
                value = normal / 100.0 - FORCE_MARGIN
                if role != target:
                    force.append(value)
                elif k < len(states) - 1:
                    guard.append(value)
                if "x" in components and role != target:     # Zhao (15): |F_x| <= mu F_z
                    mu, tangential = self.robot.description.contacts[role].friction, wrench[components.index("x")]
                    friction += [(mu * normal - tangential) / 100.0, (mu * normal + tangential) / 100.0]
            if kind == "height" and k < len(states) - 1:
                guard.append(ev.kinematics.point(target)[1].value - MARGIN * 0.1)
        return {f"(RC8) torque within bounds in {domain.name} [fraction]": np.concatenate(torque),
                f"normal forces compressive in {domain.name} [100 N]": np.asarray(force),
                f"friction cone in {domain.name}: mu F_z -+ F_x [100 N]": np.asarray(friction),
                f"guard of {domain.name} not reached before its end ({kind} of {target})": np.asarray(guard)}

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
        """A box around the start, BOX_RELATIVE |beta_k| + BOX_ABSOLUTE wide on each side: it keeps the
        solvers where the robot walks at all (SLSQP's full steps on difference Jacobians, an earlier
        solver, left that region)."""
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
    def solve(self, x0: np.ndarray, *, max_iterations: int = COST_EVALUATIONS, tolerance: float = 1e-6,
              workers: int = 1, restore_evaluations: int = 200, zhao_first: bool = True) -> MultiDomainResult:
        """Levenberg-Marquardt phases (:func:`restore_feasibility`), difference Jacobians on ``workers``
        processes:

        1. the constraints of Zhao's construction (``exact = False``: points of PZ at xi_2 = v_hip,
           v- on its zero dynamics) from the start; robust far from a gait, where the closed loop
           may fall before the heel strike (measured from the human fit: in the linear parameters
           alone, a1, a3, a5, a7, it stopped at a local minimum of the violation);
        2. the constraints of the closed loop (``exact = True``) in all of beta from there;
        3. the cost (57) on the constraints (the composite-step SQP of
           :mod:`hzd_cli.model.optimization.constrained_least_squares`), ``max_iterations`` evaluations: moves the
           gait toward the human data while the constraints hold to first order;
        4. the constraints again (Levenberg-Marquardt: removes what phase 3 left, a few Jacobians).

        The result is phase 4's point if feasible, else phase 2's if feasible, else the less
        violated. ``zhao_first=False`` skips phase 1 (a warm start from a gait of the closed loop).
        A start where the construction fails is an error naming the domain."""
        label = "optimize (HIO)"
        self.exact = not zhao_first
        if self.evaluate(x0) is None:
            raise InfeasibleError("the HIO construction fails at the start: no point of the zero dynamics surface "
                                  "or the under-actuated domain does not reach its guard",
                                  domain=self.domain_names[-1], hint="check the robot's guard_seed and the fit")
        self.equalities(x0)
        common = dict(workers=workers, step=FD_STEP, bounds=self.bounds(x0), refresh=REFRESH)
        # the restorations aim inside the tolerance only for a cost phase to start from; without one,
        # a start that meets the tolerance is the answer (a warm start from a gait returns at once)
        aim = tolerance * 1e-2 if max_iterations > 0 else tolerance
        phases: dict[str, OptimizeResult] = {}
        if zhao_first:
            phases["Zhao's construction"] = restore_feasibility(
                self, x0, label=f"{label}, Zhao's construction", max_evaluations=restore_evaluations,
                tolerance=aim, **common)
        x1 = phases["Zhao's construction"].x if zhao_first else x0
        self.exact = True
        candidates = []
        if self.evaluate(x1) is not None:
            restored = phases["closed loop"] = restore_feasibility(
                self, x1, label=f"{label}, closed loop", max_evaluations=restore_evaluations,
                tolerance=aim, **common)
            candidates = [restored.x]
            if max_iterations > 0:
                phases["cost"] = restore_feasibility(
                    self, restored.x, label=f"{label}, cost (57) on the constraints", max_evaluations=max_iterations,
                    tolerance=tolerance * 1e-2, objective=(self.cost_residuals, self.cost_residual_jacobian),
                    **common)
                phases["constraints again"] = restore_feasibility(
                    self, phases["cost"].x, label=f"{label}, constraints again", max_evaluations=restore_evaluations,
                    tolerance=tolerance * 1e-2, **common)
                candidates.insert(0, phases["constraints again"].x)
            candidates = [c for c in candidates if self.evaluate(c) is not None]
        feasible = [x for x in candidates if violation(self, x) <= tolerance]
        x = feasible[0] if feasible else min(candidates, key=lambda z: violation(self, z), default=None)
        if x is None:
            self.exact = False
            x = x1
        eqs, ineqs = self.named(x)
        ev = self.evaluate(x)
        message = "; ".join(f"{name}: {p.message}" for name, p in phases.items())
        if not self.exact:
            message += " (the closed loop could not be evaluated from Zhao's construction's point)"
        x_minus = ev.x_minus if ev is not None else self.state_minus(x[self.n_alpha + 3:])
        result = MultiDomainResult(self.gait(x), x_minus, dict(zip(self.extra_names, map(float, x[self.n_alpha:]))),
                                   self.cost(x), eqs, ineqs, False, message, int(sum(p.njev for p in phases.values())),
                                   self.evaluations, float(sum(p.seconds for p in phases.values())))
        result.success = bool(feasible) and not result.violated(tolerance)
        return result
