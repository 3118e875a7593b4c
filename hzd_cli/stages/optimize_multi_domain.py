"""``hzd optimize`` on a multi-domain cycle: Zhao's HIO problem (52).

With the human reference (Appendix A, e.g. AMBER2's three domains) the cost is the
human-data cost (57) and the constraints RC1-RC11 of
:mod:`hzd_cli.model.optimization.human_inspired`; the start is the ECWF fit (26) of the
subject with the hip offset p0 and the heel-lift and foot-flat shares of the step from the
human data.
Writes an ``optimize`` artifact that ``simulate``, ``stability`` and
``export-trajectory`` read like a single-domain one (its initial state is the designed
pre-impact state on the last domain's guard), with every constraint by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.human.subject import Subject
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.human_inspired import (
    COST_EVALUATIONS,
    HIOProblem,
    HIOSettings,
)
from hzd_cli.model.optimization.multi_domain import MultiDomainResult
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_kinematics import HumanKinematics
from hzd_cli.model.outputs.human_outputs import HumanOutputs, gait_terms
from hzd_cli.stages.fit import fit_subject
from hzd_cli.stages.optimize_inputs import warm_start

#: Equalities a multi-domain solution must meet (the issue's 1e-6).
MULTI_DOMAIN_TOL = 1e-6


@dataclass
class MultiDomainOptimizeResult:
    """Result of ``hzd optimize`` on a multi-domain cycle."""

    spec: GaitSpec
    result: MultiDomainResult
    data: HumanOutputs | None
    subject_name: str
    correlations: dict[str, float]
    coordinates: list[str]
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        r = self.result
        return {"stage": "optimize-phzd", "subject": self.subject_name, "robot": self.spec.robot.robot,
                "actuation": self.spec.actuation, "cost": r.cost, "success": r.success, "seconds": r.seconds,
                "iterations": r.iterations, "evaluations": r.evaluations, "max_equality": r.max_equality,
                "worst_inequality": r.worst_inequality, "extras": r.extras, "correlations": self.correlations,
                "v_hip": self.spec.gait.v_hip, "gait": self.spec.gait.to_dict(),
                "fixed_point": r.x_minus.tolist(), "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        r = self.result
        lines = [f"{self.subject_name}: multi-domain '{self.spec.actuation}' on '{self.spec.robot.robot}', cost "
                 f"{r.cost:.4f}, {'converged' if r.success else 'NOT converged: ' + r.message}; {r.iterations} "
                 f"Jacobians, {r.evaluations} evaluations, {r.seconds:.1f} s"]
        lines += correlation_lines(self.correlations)
        lines.append("equalities (largest |residual|):")
        lines += [f"  {k:<58}{v:10.2e}" for k, v in r.equalities.items()]
        lines.append("inequalities (smallest margin, >= 0 holds):")
        lines += [f"  {k:<58}{v:10.4g}" for k, v in r.inequalities.items()]
        lines += [f"  {k} = {v:.5f}" for k, v in r.extras.items()]
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        r = self.result
        with write_artifact(path, "optimize", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(self.spec.to_dict(), sort_keys=False)
            h5.attrs.update({"combination": "multi_domain", "subject": self.subject_name, "cost": r.cost,
                             "success": r.success, "message": r.message, "seconds": r.seconds,
                             "iterations": r.iterations, "evaluations": r.evaluations, "multi_domain": True})
            g = h5.create_group("constraints")
            g.create_group("equalities").attrs.update(r.equalities)
            g.create_group("inequalities").attrs.update(r.inequalities)
            g.create_group("extras").attrs.update(r.extras)
            h5.create_dataset("fixed_point/x_minus", data=r.x_minus)
            h5["fixed_point"].create_dataset("coordinates", data=self.coordinates, dtype=h5py.string_dtype())
            if self.data is not None:
                write_human_outputs(h5, self.data, self.correlations)
            for key, value in r.curves.items():
                h5.create_dataset(f"curves/{key}", data=value)


def human_start(system: HybridSystem, subject: Subject,
                names: tuple[str, ...]) -> tuple[Gait, float, tuple[float, float]]:
    """The ECWF fit (26) of the outputs as a gait, the human hip offset p0 [m] and the shares of the
    step at heel lift and at foot flat (the ends of v^i and v+)."""
    fit = fit_subject(subject, names, "ecwf")
    params = fit.params()
    gait = Gait(names[0], float(params[names[0]][0]), names[1:], {n: "ecwf" for n in names[1:]},
                {n: params[n] for n in names[1:]})
    p0 = float(np.asarray(output(names[0])(HumanKinematics.of_subject(subject)))[0])
    events = (subject.metadata or {}).get("events", {})
    shares = (float(events.get("stance_heel_lift", {}).get("mean_fraction", 0.5)),
              float(events.get("stance_foot_flat", {}).get("mean_fraction", 0.15)))
    return system.gait_for(gait), p0, shares


def write_human_outputs(h5: h5py.File, data: HumanOutputs, correlations: dict[str, float]) -> None:
    """The ``human`` group of an optimize artifact: the human outputs the cost compares with."""
    group = h5.create_group("human")
    group.create_dataset("t", data=data.t)
    for name, y in data.y.items():
        o = group.create_group(name)
        o.create_dataset("data", data=y)
        o.attrs.update({"weight": data.weight[name], "correlation": correlations[name]})


def declared_outputs(config, system: HybridSystem) -> tuple[str, ...]:
    """The velocity-modulating output (``--velocity-output``) and every output the cycle's domains declare."""
    return tuple(dict.fromkeys([config.velocity_output] + [n for d in system.domains for n in (d.spec.outputs or ())]))


def correlations_of(data: HumanOutputs, gait: Gait) -> dict[str, float]:
    """Correlation of each desired output with the human data (NaN for a constant reference)."""
    functions, params = gait_terms(gait)
    return {n: data.correlation(n, functions[n], params[n]) for n in functions}


def correlation_lines(correlations: dict[str, float]) -> list[str]:
    """The reports' table of correlations; an output whose human reference is constant has none."""
    return [f"{'output':<12}{'correlation':>12}"] + [
        f"{n:<12}{c:12.4f}" if np.isfinite(c) else f"{n:<12}{'-':>12}  (the human reference is constant)"
        for n, c in correlations.items()]


def run_multi_domain(config, choice: RobotChoice, system: HybridSystem) -> MultiDomainOptimizeResult:
    """Solve the HIO problem for the subject's human reference and write the artifact."""
    subject = read_subject_csv(config.subject)
    names = declared_outputs(config, system)
    if len(names) < 2:
        raise ConfigError(f"the domains of cycle '{system.variant}' declare no outputs", key="actuation",
                          hint="list each domain's outputs in the robot YAML (docs/robots.md)")
    start, p0, shares = human_start(system, subject, names)
    data = HumanOutputs.of_subject(subject, names)
    settings = HIOSettings(sigma=config.sigma, h_max=config.h_max, min_step_length=config.min_step_length,
                           max_step_time=config.max_step_time or 2.0 * data.duration, epsilon=config.epsilon)
    problem = HIOProblem(system, data, start, settings)
    warm = warm_start(config, system)
    if warm is not None:
        x0 = problem.start_from_gait(warm.gait, warm.initial_state)
    else:
        x0 = problem.start_vector(start, p0, shares[0], data.duration, shares[1])
    result = problem.solve(x0,
                           max_iterations=COST_EVALUATIONS if config.max_iterations is None else config.max_iterations,
                           tolerance=MULTI_DOMAIN_TOL, workers=config.workers,
                           restore_evaluations=config.restore_evaluations, zhao_first=warm is None)
    if not result.success:
        violated = result.violated(MULTI_DOMAIN_TOL)
        listing = "; ".join(f"{k} (by {v:.3g})" for k, v in sorted(violated.items(), key=lambda kv: -kv[1])[:4])
        raise InfeasibleError(f"the HIO problem was not solved to {MULTI_DOMAIN_TOL:g} ({result.message}); at the "
                              f"best point: {listing or 'solver did not converge'}", domain=system.domains[-1].name,
                              residuals=violated, hint="raise --max-iterations, loosen --min-step-length or --h-max")
    spec = GaitSpec(choice, system.variant, result.gait, config.epsilon, None, result.x_minus, Path(config.subject))
    out = MultiDomainOptimizeResult(spec, result, data, subject.name, correlations_of(data, result.gait),
                                    list(system.robot.coordinates))
    path = config.output or Path("out") / f"{Path(config.subject).stem}.{system.robot.name}.optimize.h5"
    out.write(path, as_dict(config), {"subject": config.subject})
    out.artifact = path
    return out
