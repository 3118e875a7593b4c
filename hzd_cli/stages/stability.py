"""Stage ``stability``: Poincare map eigenvalues of a gait (Ames Sect. 2 and 6).

Newton's method finds the fixed point of the return map on the guard, starting from the
gait's point (the optimizer's (vartheta, vartheta_dot)); central differences give the
Jacobian there (step justified in :mod:`hzd_cli.model.stability.poincare`). The dominant
eigenvalue is checked against the step-to-step contraction of a simulation perturbed
along its eigenvector, the independent check an FD Jacobian needs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, closed_loop_of, load_gait, start_state
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.stability.poincare import (
    StabilityResult,
    section_point,
    stability,
)
from hzd_cli.stages.stability_config import StabilityConfig


@dataclass
class StabilityStageResult:
    """Eigenvalues, fixed point and the independent contraction check."""

    spec: GaitSpec
    loop: ClosedLoop
    result: StabilityResult
    x_start: np.ndarray
    contraction: float | None
    seconds: float
    verify_seconds: float
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        r = self.result
        return {"stage": "stability", "gait": str(self.spec.source), "epsilon": self.loop.epsilon,
                "stable": r.stable, "max_magnitude": float(np.max(r.magnitudes)),
                "magnitudes": r.magnitudes.tolist(), "eigenvalues_real": r.eigenvalues.real.tolist(),
                "eigenvalues_imag": r.eigenvalues.imag.tolist(), "map_iterations": r.map_iterations,
                "newton_iterations": r.newton_iterations,
                "fixed_point_residual": r.residual, "distance_to_given_point": r.distance,
                "contraction_of_perturbed_simulation": self.contraction, "seconds": self.seconds,
                "verify_seconds": self.verify_seconds, "fixed_point": r.fixed_point.tolist(),
                "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        r = self.result
        mags = ", ".join(f"{m:.4f}" for m in r.magnitudes)
        verdict = "STABLE (all |lambda| < 1)" if r.stable else "UNSTABLE (an eigenvalue has |lambda| >= 1)"
        lines = [f"{verdict}; eps = {self.loop.epsilon:g}, FD step {r.step:g}, {self.seconds:.2f} s",
                 f"|lambda|: {mags}",
                 f"fixed point: {r.map_iterations} iterations of the map, then {r.newton_iterations} Newton "
                 f"iterations, |P(x*) - x*| = {r.residual:.2e}, "
                 f"distance to the gait's point {r.distance:.2e}"]
        if self.contraction is not None:
            lines.append(f"check: a simulation perturbed along the dominant eigenvector contracts by "
                         f"{self.contraction:.4f} per step (dominant |lambda| {np.max(r.magnitudes):.4f}; "
                         f"{self.verify_seconds:.2f} s)")
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        r = self.result
        spec = GaitSpec(self.spec.robot, self.spec.actuation, self.spec.gait, self.loop.epsilon, self.spec.y1_gain,
                        r.fixed_point, self.spec.subject)
        with write_artifact(path, "stability", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(spec.to_dict(), sort_keys=False)
            h5.attrs["stable"] = r.stable
            h5.attrs["max_magnitude"] = float(np.max(r.magnitudes))
            h5.attrs["contraction"] = np.nan if self.contraction is None else self.contraction
            for key, value in (("eigenvalues", r.eigenvalues), ("magnitudes", r.magnitudes),
                               ("jacobian", r.jacobian), ("fixed_point", r.fixed_point), ("given_point", self.x_start)):
                h5.create_dataset(key, data=value)


def contraction_check(sim: Simulator, result: StabilityResult, steps: int, size: float = 1e-3,
                      floor: float = 1e-7) -> float:
    """Geometric-mean ratio of successive deviations of a run perturbed along the dominant eigenvector.

    Ratios are taken while the deviation stays above ``floor`` (well above the integration
    noise); a perturbation that falls below it within one step gives the one-step ratio.
    """
    chart = result.chart          # the eigenvectors' coordinates (module poincare: a new chart may rotate them)
    w, V = np.linalg.eig(result.jacobian)
    k = int(np.argmax(np.abs(w)))
    direction = np.real(V[:, k]) if abs(np.imag(w[k])) < 1e-12 else np.real(V[:, k]) + np.imag(V[:, k])
    direction /= np.linalg.norm(direction)
    centre = chart.coordinates(result.fixed_point)
    deviations = [size]
    for end in sim.run(chart.state(centre + size * direction), steps, record=False, check=False).step_ends:
        deviations.append(float(np.linalg.norm(chart.coordinates(end) - centre)))
    d = np.asarray(deviations)
    usable = int(np.argmax(d[1:] < floor)) + 1 if np.any(d[1:] < floor) else len(d)
    ratios = d[1:usable] / d[:usable - 1] if usable > 1 else d[1:2] / d[:1]
    return float(np.exp(np.mean(np.log(ratios))))


def run_stability(config: StabilityConfig) -> StabilityStageResult:
    """The ``stability`` stage."""
    spec = load_gait(config.gait)
    loop = closed_loop_of(spec, config.epsilon)
    sim = Simulator(loop, Tolerances(config.rtol, config.atol))
    x_start = start_state(spec, loop)

    def return_map(x: np.ndarray) -> np.ndarray:
        return sim.run(x, 1, record=False, check=False).step_ends[0]

    t0 = time.perf_counter()
    last = loop.system.domains[-1]
    result = stability(return_map, loop.robot, last.contacts, section_point(last), x_start, step=config.step)
    seconds = time.perf_counter() - t0
    contraction, verify_seconds = None, 0.0
    if config.verify and config.verify_steps >= 3:
        t1 = time.perf_counter()
        contraction = contraction_check(sim, result, config.verify_steps)
        verify_seconds = time.perf_counter() - t1
    out = StabilityStageResult(spec, loop, result, x_start, contraction, seconds, verify_seconds)
    path = config.output or Path("out") / f"{Path(config.gait).stem}.stability.h5"
    out.write(path, as_dict(config), {"gait": config.gait})
    out.artifact = path
    return out
