"""``hzd optimize`` on a single-domain cycle by Ames Theorem 1: the parameters closest to the human data that
yield PHZD.

Ames Theorem 1 / Jiang (10) on a single-domain robot: minimize the human-data cost (11)
subject to (C1)-(C3) and tau(vartheta) <= t^H[K] (fully actuated, no simulation inside the problem),
or (C2') for full HZD; with the ankle unactuated (Ames Sect. 6) the partial zero
dynamics are the classical ones, and periodicity of the zero dynamics over the step is
imposed through the closed-form restricted Poincare map of the zero dynamics (one
unactuated degree of freedom with a point contact, :mod:`hzd_cli.model.zero_dynamics.hybrid_zero_dynamics`).
Fully actuated partial-HZD gaits are solved by multi-start IPOPT with exact derivatives
(:mod:`hzd_cli.model.optimization.phzd_search`); full HZD (C2') and the under-actuated gaits still
by SLSQP (:mod:`hzd_cli.model.optimization.phzd_problem`): IPOPT does not converge on (C2') from
the fit (docs/performance.md), and the direct-collocation back-end replaces the under-actuated path.
The solution's step is then simulated from its x^- with every admissibility check
(:func:`simulated_check`); only a gait that passes gets an ``optimize`` artifact with alpha*, the
fixed point and the residuals, and a table like Ames Table 2.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InfeasibleError, SimulationError
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, closed_loop_of
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.design_check import STEP_TOLERANCE, periodic_step
from hzd_cli.model.optimization.phzd_nlp import PHZDTargets
from hzd_cli.model.optimization.phzd_problem import OptimizationResult, PHZDProblem
from hzd_cli.model.optimization.phzd_search import PHZDSearch
from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.zero_dynamics.closed_form_periodicity import ClosedFormPeriodicity
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import HybridZeroDynamics
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.stages.fit import FitResult, fit_subject
from hzd_cli.stages.optimize_config import OptimizeConfig
from hzd_cli.stages.optimize_inputs import require_outputs
from hzd_cli.stages.output_selection import selected_outputs

#: Equality tolerance a solution must meet to be accepted (Theorem 1's (C1), (C2)).
FEASIBILITY_TOL = 1e-8


@dataclass
class OptimizeResult:
    """Result of ``hzd optimize``: alpha*, the fixed point and the fit to the human data.

    Attributes:
        step_length: Swing foot ahead of the stance foot at impact [m].
        coordinates: The robot's coordinate names (order of the fixed point).
        simulated_difference: Largest |x_end - x^-| of the simulator's step from x^- (but base x).
        simulated_step_time: That step's duration [s] (tau(vartheta) is the hip's travel over v_hip, not a
            time: a hip that slows mid-step makes the step longer).
    """

    spec: GaitSpec
    result: OptimizationResult
    data: HumanOutputs
    combination: str
    subject_name: str
    step_length: float
    coordinates: list[str]
    simulated_difference: float = float("nan")
    simulated_step_time: float = float("nan")
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        r, p = self.result, self.result.point
        return {"stage": "optimize-phzd", "subject": self.subject_name, "outputs": self.combination,
                "actuation": self.spec.actuation, "cost": r.cost, "success": r.success, "seconds": r.seconds,
                "iterations": r.iterations, "starts": r.starts, "correlations": r.correlations,
                "residuals": {"C1": float(np.max(np.abs(p.c1))), "C2": float(np.max(np.abs(p.c2))),
                              "C2_full": float(abs(p.c2_full)), "C3": float(p.c3)},
                "tau_end": p.tau_end, "step_duration": self.data.duration, "v_hip": self.spec.gait.v_hip,
                "step_length": self.step_length, "simulated_step_difference": self.simulated_difference,
                "simulated_step_time": self.simulated_step_time,
                "gait": self.spec.gait.to_dict(), "fixed_point": p.x_minus.tolist(),
                "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        r, p, g = self.result, self.result.point, self.spec.gait
        head = (f"{self.subject_name}: {self.combination} on '{self.spec.robot.robot}' ({self.spec.actuation} "
                f"actuation), cost (11) {r.cost:.4f}, {'converged' if r.success else 'NOT converged: ' + r.message}; "
                f"{r.starts} starts, {r.iterations} iterations, {r.seconds:.2f} s")
        rows = [f"{'output':<11}{'v':>9}{'a1':>9}{'a2':>9}{'a3':>9}{'a4':>9}{'a5':>9}{'cost':>9}{'cor.':>9}"]
        rows.append(f"{g.velocity_output:<11}{g.v_hip:9.4f}{'':>45}{r.output_costs[g.velocity_output]:9.4f}"
                    f"{r.correlations[g.velocity_output]:9.4f}")
        for name in g.outputs:
            cells = "".join(_cell(a) for a in g.params[name])
            rows.append(f"{name:<11}{'*':>9}{cells}{r.output_costs[name]:9.4f}{r.correlations[name]:9.4f}")
        checks = (f"(C1) max |y2(vartheta)| = {np.max(np.abs(p.c1)):.2e}, (C2) max = {np.max(np.abs(p.c2)):.2e}, "
                  f"(C3) dh/dt = {p.c3:.3f} m/s, tau(vartheta) = {p.tau_end:.4f} s (t_K = {self.data.duration:.4f} s); "
                  f"simulated step: admissible, {self.simulated_step_time:.4f} s, back at x^- to "
                  f"{self.simulated_difference:.1e}")
        return "\n".join([head, *rows, checks] + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        r, p = self.result, self.result.point
        with write_artifact(path, "optimize", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(self.spec.to_dict(), sort_keys=False)
            h5.attrs["combination"] = self.combination
            h5.attrs["subject"] = self.subject_name
            h5.attrs["cost"] = r.cost
            h5.attrs["success"] = r.success
            h5.attrs["message"] = r.message
            h5.attrs["seconds"] = r.seconds
            h5.attrs["simulated_step_difference"] = self.simulated_difference
            h5.attrs["simulated_step_time"] = self.simulated_step_time
            g = h5.create_group("fixed_point")
            for key in ("q_minus", "v_minus", "q_plus", "v_plus", "c1", "c2"):
                g.create_dataset(key, data=getattr(p, key))
            g.attrs.update({"tau_end": p.tau_end, "c3": p.c3, "c2_full": p.c2_full})
            g.create_dataset("coordinates", data=self.coordinates, dtype=h5py.string_dtype())
            hd = h5.create_group("human")
            hd.create_dataset("t", data=self.data.t)
            for name, y in self.data.y.items():
                o = hd.create_group(name)
                o.create_dataset("data", data=y)
                o.attrs.update({"weight": self.data.weight[name], "cost": r.output_costs[name],
                                "correlation": r.correlations[name]})
            h5.create_dataset("history", data=np.array(r.history, dtype=float).reshape(-1, 3))


#: Under-actuated gaits: the step may last at most this many times t^H[K] (or --max-step-time). The cost (11)
#: compares the outputs along tau as if it were the human's time, but an under-actuated hip's speed is not
#: held, and without the row it can nearly stop mid-step (docs/limits.md).
MAX_STEP_TIME_RATIO = 1.5


def start_gait(names: tuple[str, ...], fit: FitResult) -> Gait:
    """The unconstrained fit as a gait (the first start of the search)."""
    missing = [n for n in names if n not in fit.fits]
    if missing:
        raise ConfigError(f"the fit artifact has no fit of '{missing[0]}'", key="fit",
                          hint="fit the same outputs, e.g. hzd fit SUBJECT --outputs all")
    return Gait(names[0], float(fit.fits[names[0]].params[0]), names[1:],
                {n: fit.fits[n].function for n in names[1:]}, {n: fit.fits[n].params.copy() for n in names[1:]})


def simulated_check(spec: GaitSpec, domain: str) -> tuple[float, float]:
    """The solution's step simulated from x^- with every admissibility check (Theorem 1's rows do not
    hold the stance force along the step): its return to x^- [rad, m, rad/s, m/s] and its duration [s];
    raises InfeasibleError naming what fails, so that no artifact is written for a gait the simulator refuses."""
    try:
        difference, duration = periodic_step(closed_loop_of(spec), spec.initial_state)
    except SimulationError as error:
        raise InfeasibleError(f"the optimized gait fails the simulator's check: {error}", domain=error.domain,
                              hint="try more --starts, another --seed or another output combination") from None
    if not difference <= STEP_TOLERANCE:
        raise InfeasibleError(f"the simulated step does not return to the optimized x^-: it differs by "
                              f"{difference:.3g} (more than {STEP_TOLERANCE:g})", domain=domain)
    return difference, duration


def run_theorem1(config: OptimizeConfig, choice: RobotChoice, system: HybridSystem) -> OptimizeResult:
    """Solve Theorem 1's problem for the subject and write the artifact (none if it is not solved)."""
    names = selected_outputs(config.outputs)
    if len(names) != 4 and config.robot == "kneed_biped":
        raise ConfigError("the kneed biped needs four outputs (one velocity-modulating, three position)",
                          key="outputs", hint="use Y1..Y6")
    combination = next((k for k, v in COMBINATIONS.items() if v == names), ",".join(names))
    require_outputs(system, names)
    subject = read_subject_csv(config.subject)
    fit = FitResult.read(config.fit) if config.fit else fit_subject(subject, names, "cwf")
    data = HumanOutputs.of_subject(subject, names)
    constraints = PHZDConstraints(system)
    periodicity = None
    if system.domains[0].actuation == "under":
        try:
            periodicity = ClosedFormPeriodicity(HybridZeroDynamics(system, constraints), MAX_STEP_TIME_RATIO * (
                data.duration if config.max_step_time is None else float(config.max_step_time)))
        except ValueError as error:
            raise ConfigError(f"under-actuated gaits of '{config.robot}' are not supported: {error}",
                              key="actuation") from None
    template = start_gait(names, fit)
    if config.speed is not None:
        template = template.with_vector(np.concatenate([[config.speed], template.vector()[1:]]))
    if periodicity is None and config.hzd == "partial":
        targets = PHZDTargets(False, data.duration if config.max_step_time is None
                              else float(config.max_step_time), config.speed, config.step_length)
        problem = PHZDSearch(constraints, data, template, targets)
    else:
        problem = PHZDProblem(constraints, data, template, full_hzd=config.hzd == "full", periodicity=periodicity,
                              max_step_time=config.max_step_time, speed=config.speed, step_length=config.step_length)
    result = problem.solve(problem.template, starts=config.starts, seed=config.seed, tolerance=FEASIBILITY_TOL)
    if not result.success:
        best = min((result.gait.vector(), problem.template.vector()), key=problem.violation)
        violated = problem.violations(best)
        listing = "; ".join(f"{k} (by {v:.3g})" for k, v in sorted(violated.items(), key=lambda kv: -kv[1])[:4])
        raise InfeasibleError(f"no start satisfied the PHZD constraints to {FEASIBILITY_TOL:g}; at the best point "
                              f"found: {listing or 'solver: ' + result.message}", domain=system.domains[0].name,
                              residuals=violated,
                              hint="try more --starts, another --seed, another output combination or a looser "
                                   "bound")
    spec = GaitSpec(choice, config.actuation, result.gait.with_tau_offset(result.point.tau_start), config.epsilon,
                    None, result.point.x_minus, Path(config.subject))
    out = OptimizeResult(spec, result, data, combination, subject.name,
                         constraints.step_length(result.point.q_minus), list(system.robot.coordinates),
                         *simulated_check(spec, system.domains[0].name))
    path = config.output or Path("out") / f"{Path(config.subject).stem}.{combination}.optimize.h5"
    inputs = {"subject": config.subject} | ({"fit": config.fit} if config.fit else {})
    out.write(path, as_dict(config), inputs)
    out.artifact = path
    return out


def _cell(a: float) -> str:
    """A parameter in the table's 9 columns: fixed point, or exponent where that would not fit or show it
    (a critically damped output's a2 near zero and its a3 = b / a2, docs/performance.md)."""
    return f"{a:9.4f}" if a == 0.0 or 1e-2 <= abs(a) < 1e4 else f"{a:9.2e}"
