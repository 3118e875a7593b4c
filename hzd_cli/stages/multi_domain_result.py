"""What the multi-domain optimize methods write and print: the artifact of a multi-domain gait.

The SLIP-inspired method (:mod:`hzd_cli.stages.optimize_slip_inspired`, Zhao (63)) writes a
:class:`MultiDomainOptimizeResult` (no human data: its reference is the SLIP's); the collocation
method (:mod:`hzd_cli.stages.optimize_collocation`) uses the outputs the cycle declares, the human
data of the artifact and the correlations with it from here. The artifact's initial state is the
designed pre-impact state on the last domain's guard, so ``simulate``, ``stability`` and
``export-trajectory`` read it like a single-domain one, with every constraint by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.design_check import DesignCheck
from hzd_cli.model.optimization.multi_domain import MultiDomainResult
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs, gait_terms

#: Equalities a multi-domain solution must meet (the issue's 1e-6).
MULTI_DOMAIN_TOL = 1e-6


@dataclass
class MultiDomainOptimizeResult:
    """Result of ``hzd optimize`` on a multi-domain cycle, with the check its gait passed."""

    spec: GaitSpec
    result: MultiDomainResult
    subject_name: str
    correlations: dict[str, float]
    coordinates: list[str]
    check: DesignCheck
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        r = self.result
        return {"stage": "optimize-phzd", "subject": self.subject_name, "robot": self.spec.robot.robot,
                "actuation": self.spec.actuation, "cost": r.cost, "success": r.success, "seconds": r.seconds,
                "iterations": r.iterations, "evaluations": r.evaluations, "max_equality": r.max_equality,
                "worst_inequality": r.worst_inequality, "extras": r.extras, "correlations": self.correlations,
                "step_difference": self.check.state_difference, "max_eigenvalue": self.check.max_eigenvalue,
                "v_hip": self.spec.gait.v_hip, "gait": self.spec.gait.to_dict(),
                "fixed_point": r.x_minus.tolist(), "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        r = self.result
        lines = [f"{self.subject_name}: multi-domain '{self.spec.actuation}' on '{self.spec.robot.robot}', cost "
                 f"{r.cost:.4f}, {'converged' if r.success else 'NOT converged: ' + r.message}; {r.iterations} "
                 f"Jacobians, {r.evaluations} evaluations, {r.seconds:.1f} s"]
        c = self.check
        lines.append(f"check at eps = {self.spec.epsilon:g}: {c.simulated_steps} steps admissible, back at x^- to "
                     f"{c.state_difference:.2e}; largest |lambda| {c.max_eigenvalue:.4f}")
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
                             "iterations": r.iterations, "evaluations": r.evaluations, "multi_domain": True,
                             "step_difference": self.check.state_difference,
                             "max_eigenvalue": self.check.max_eigenvalue})
            g = h5.create_group("constraints")
            g.create_group("equalities").attrs.update(r.equalities)
            g.create_group("inequalities").attrs.update(r.inequalities)
            g.create_group("extras").attrs.update(r.extras)
            h5.create_dataset("fixed_point/x_minus", data=r.x_minus)
            h5["fixed_point"].create_dataset("coordinates", data=self.coordinates, dtype=h5py.string_dtype())
            for key, value in r.curves.items():
                h5.create_dataset(f"curves/{key}", data=value)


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
