"""``hzd optimize`` by direct collocation: the gait problem of a cycle, solved by IPOPT and checked.

The reference's cost (human data: Zhao (57), Ames (11)) over the transcribed step of the
closed loop (:mod:`hzd_cli.model.optimization.collocation`), solved by IPOPT
(:func:`~hzd_cli.model.optimization.gait_search.search_gait`), then checked by the product's
own simulator and Poincare map (:func:`~hzd_cli.model.optimization.design_check.check_design`):
an artifact is written only for a gait that walks admissibly and is stable; otherwise a clear
error names the domain and the constraint. The artifact is read by ``simulate``, ``stability``
and ``export-trajectory`` like any optimize artifact (its initial state is the simulated
gait's fixed point on the last guard).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.human.subject import Subject
from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec, load_gait
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.initial_guess import from_closed_loop
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.design_check import DesignCheck, check_design
from hzd_cli.model.optimization.gait_design import GaitDesign
from hzd_cli.model.optimization.gait_search import search_gait
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.outputs.human_outputs import gait_terms
from hzd_cli.model.simulation.closed_loop import ClosedLoop

log = logging.getLogger(__name__)

#: Intervals per step when --intervals is not given, shared among the domains (at least
#: MIN_INTERVALS each): Hermite-Simpson's state error at a step's end is then ~5e-3 for the
#: kneed biped (docs/optimize.md).
STEP_INTERVALS, MIN_INTERVALS = 24, 6
#: Longest domain, relative to the human step [-]: a gait no slower than this (the cost compares
#: the walking functions in tau, which does not see the time a step takes).
MAX_DURATION_RATIO = 1.5
#: IPOPT for a design: first derivatives (L-BFGS with a longer memory than IPOPT's default 6,
#: which oscillates on these problems) and an 'acceptable' stop once the cost no longer moves
#: with every constraint met to 1e-6.
IPOPT_OPTIONS = IpoptOptions(tol=1e-6, acceptable_tol=1e-4, limited_memory_max_history=20, progress_every=10,
                             extra={"acceptable_iter": 10, "acceptable_constr_viol_tol": 1e-6,
                                    "acceptable_obj_change_tol": 1e-7})


@dataclass
class DesignResult:
    """Result of ``hzd optimize`` by collocation: the design, its check and the fit to the reference."""

    spec: GaitSpec
    design: GaitDesign
    check: DesignCheck
    subject_name: str
    correlations: dict[str, float]
    coordinates: list[str]
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        d, c = self.design, self.check
        return {"stage": "optimize-phzd", "method": "collocation", "subject": self.subject_name,
                "robot": self.spec.robot.robot, "actuation": self.spec.actuation, "cost": d.cost,
                "success": True, "status": d.status, "iterations": d.iterations, "seconds": d.seconds,
                "variables": d.size[0], "constraints": d.size[1], "jacobian_nonzeros": d.size[2],
                "max_violation": d.max_violation, "correlations": self.correlations,
                "designed_vs_simulated_state": c.state_difference, "designed_vs_simulated_time": c.time_difference,
                "max_eigenvalue": c.max_eigenvalue, "v_hip": self.spec.gait.v_hip,
                "step_duration": sum(s.duration for s in d.steps), "gait": self.spec.gait.to_dict(),
                "fixed_point": self.spec.initial_state.tolist(),
                "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        d, c = self.design, self.check
        lines = [f"{self.subject_name}: '{self.spec.actuation}' on '{self.spec.robot.robot}' by direct collocation, "
                 f"{d.cost_label} {d.cost:.4f}; IPOPT {d.status}, {d.iterations} iterations, {d.seconds:.1f} s; "
                 f"{d.size[0]} variables, {d.size[1]} constraints, {d.size[2]} Jacobian nonzeros",
                 f"{'output':<12}{'correlation':>12}"]
        lines += [f"{n:<12}{v:12.4f}" for n, v in self.correlations.items()]
        lines += [f"domain {s.name}: {s.duration:.4f} s" for s in d.steps]
        lines.append(f"largest constraint violation {d.max_violation:.2e}; simulated step vs designed: state "
                     f"{c.state_difference:.2e}, time {c.time_difference:.2e} s; {c.simulated_steps} steps "
                     f"admissible; largest Poincare eigenvalue magnitude {c.max_eigenvalue:.4f}")
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path], data) -> None:
        d, c = self.design, self.check
        with write_artifact(path, "optimize", config=config, inputs=inputs) as h5:
            h5.attrs["gait_yaml"] = yaml.safe_dump(self.spec.to_dict(), sort_keys=False)
            h5.attrs.update({"combination": self.spec.actuation, "subject": self.subject_name, "cost": d.cost,
                             "success": True, "message": d.status, "seconds": d.seconds, "iterations": d.iterations,
                             "method": "collocation", "max_eigenvalue": c.max_eigenvalue,
                             "designed_vs_simulated_state": c.state_difference})
            h5.create_group("constraints").attrs.update(d.violations)
            fp = h5.create_group("fixed_point")
            fp.create_dataset("x_minus", data=self.spec.initial_state)
            fp.create_dataset("designed_x_minus", data=d.x_minus)
            fp.create_dataset("coordinates", data=self.coordinates, dtype=h5py.string_dtype())
            if c.stability is not None:
                fp.create_dataset("eigenvalues", data=np.abs(c.stability.eigenvalues))
            for step in d.steps:
                g = h5.create_group(f"design/{step.name}")
                g.create_dataset("t", data=step.t)
                g.create_dataset("x", data=step.x)
                g.create_dataset("u", data=step.u)
            hd = h5.create_group("human")
            hd.create_dataset("t", data=data.t)
            for name, y in data.y.items():
                o = hd.create_group(name)
                o.create_dataset("data", data=y)
                o.attrs.update({"weight": data.weight[name], "correlation": self.correlations.get(name, np.nan)})


def transcription_settings(config, system: HybridSystem, duration: float) -> TranscriptionSettings:
    """The problem's constants from the options and the human step's duration [s]."""
    n = len(system)
    if config.intervals:
        try:
            intervals = tuple(int(k) for k in str(config.intervals).split(","))
        except ValueError:
            raise ConfigError(f"'{config.intervals}' is not a list of integers", key="intervals") from None
        if len(intervals) == 1:
            intervals *= n
        if len(intervals) != n or min(intervals) < 2:
            raise ConfigError(f"needs one count >= 2 per domain ({n} domains) or one for all", key="intervals")
    else:
        intervals = (max(MIN_INTERVALS, STEP_INTERVALS // n),) * n
    friction = config.friction if config.friction is not None else n > 1
    return TranscriptionSettings(epsilon=config.epsilon, intervals=intervals, sigma=config.sigma, h_max=config.h_max,
                                 min_step_length=config.min_step_length if n > 1 else 0.0,
                                 max_step_time=config.max_step_time or (duration if n == 1 else 2.0 * duration),
                                 max_duration=MAX_DURATION_RATIO * duration, friction=friction,
                                 force_margin=0.005 if n > 1 else 0.0)


def warm_start(config, system: HybridSystem) -> GaitSpec | None:
    """The gait to start from: ``--start``, else the robot's shipped one (robot YAML ``start:``)
    unless ``--from-scratch``, else None; it must hold its state on the last guard."""
    path = config.start or (None if config.from_scratch else system.robot.description.start)
    if path is None:
        return None
    warm = load_gait(path)
    if warm.initial_state is None:
        raise ConfigError("the start gait has no initial_state (its state on the last guard)", key="start", file=path)
    return warm


def run_design(config, choice: RobotChoice, system: HybridSystem, subject: Subject, names: tuple[str, ...],
               function: str) -> DesignResult:
    """Design, check and write the gait of ``system`` closest to the subject's data."""
    reference = HumanReference.of(subject, names, function, system.robot)
    settings = transcription_settings(config, system, reference.data.duration)
    warm = warm_start(config, system)
    start = None
    if warm is not None:
        log.info("starting from the gait in %s", warm.source)
        start = from_closed_loop(ClosedLoop(system, warm.gait, warm.epsilon), warm.initial_state,
                                 settings.fractions_of(system))
    options = IpoptOptions(**{**IPOPT_OPTIONS.__dict__, "max_iter": config.max_iterations or IPOPT_OPTIONS.max_iter})
    design = search_gait(system, reference, settings, options, start)
    loop = ClosedLoop(system, design.gait, config.epsilon)
    check = check_design(loop, design, friction=settings.friction)
    if not check.passed:
        raise InfeasibleError(f"the designed gait fails its check: {check.reason()}",
                              domain=check.failure.domain if check.failure else system.domains[-1].name,
                              hint="a finer mesh (--intervals) makes the designed step closer to the simulated one")
    x_minus = check.stability.fixed_point
    spec = GaitSpec(choice, system.variant, design.gait, config.epsilon, None, x_minus, Path(subject.path))
    functions, params = gait_terms(design.gait)
    correlations = {n: reference.data.correlation(n, functions[n], params[n]) for n in functions if n in reference.data.y}
    out = DesignResult(spec, design, check, subject.name, correlations, list(system.robot.coordinates))
    path = config.output or Path("out") / f"{Path(subject.path).stem}.{system.robot.name}.optimize.h5"
    out.write(path, as_dict(config), {"subject": Path(subject.path)}, reference.data)
    out.artifact = path
    return out


def with_reference_subject(config, description) -> Any:
    """The options with the robot YAML's reference subject (``subject:``) where none is given."""
    if config.subject is not None or description.subject is None:
        return config
    log.info("using the robot's reference subject %s (robot YAML 'subject:')", description.subject)
    return replace(config, subject=description.subject)
