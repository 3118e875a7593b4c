"""One gait experiment: fit, optimize, simulate and analyse a subject, stage after stage.

The reproductions and ``hzd run`` chain the stages through their artifacts, exactly as a
user would on the command line; this module holds that chain once.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hzd_cli.errors import HzdError
from hzd_cli.stages.figures.plot import FiguresConfig, run_figures
from hzd_cli.stages.fit import FitConfig, FitResult, run_fit
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.optimize_theorem1 import OptimizeResult
from hzd_cli.stages.simulate import SimulateConfig, SimulateResult, run_simulate
from hzd_cli.stages.stability import (
    StabilityConfig,
    StabilityStageResult,
    run_stability,
)


@dataclass
class Experiment:
    """The artifacts and results of one subject x combination x actuation run.

    Attributes:
        name: Label of the run (used in file names).
        fit, optimize, simulate, stability: Stage results (None where a stage failed).
        error: Message of the stage that failed, or None.
        seconds: Wall-clock time per stage [s].
        figures: The figures written for the artifacts (when asked for), else None.
    """

    name: str
    fit: FitResult | None = None
    optimize: OptimizeResult | None = None
    simulate: SimulateResult | None = None
    stability: StabilityStageResult | None = None
    error: str | None = None
    seconds: dict[str, float] | None = None
    figures: list[Path] | None = None

    @property
    def max_eigenvalue(self) -> float:
        return float(np.max(self.stability.result.magnitudes)) if self.stability else float("nan")


def run_experiment(subject: Path, out_dir: Path, *, combination: str = "Y1", actuation: str = "full",
                   robot: str = "kneed_biped", params: str | None = None, starts: int = 3, steps: int = 10,
                   epsilon: float = 20.0, name: str | None = None) -> Experiment:
    """fit -> optimize -> simulate -> stability for one subject; a failing stage is recorded, not raised."""
    label = name or f"{Path(subject).stem}.{combination}.{actuation}"
    exp = Experiment(label, seconds={})
    out_dir.mkdir(parents=True, exist_ok=True)
    stages = (
        ("fit", lambda: run_fit(FitConfig(subject=Path(subject), outputs=combination,
                                          output=out_dir / f"{label}.fit.h5"))),
        ("optimize", lambda: run_optimize(OptimizeConfig(subject=Path(subject), robot=robot, params=params,
                                                         outputs=combination, actuation=actuation,
                                                         fit=exp.fit.artifact, starts=starts, epsilon=epsilon,
                                                         output=out_dir / f"{label}.optimize.h5"))),
        ("simulate", lambda: run_simulate(SimulateConfig(gait=exp.optimize.artifact, steps=steps,
                                                         output=out_dir / f"{label}.simulate.h5"))),
        ("stability", lambda: run_stability(StabilityConfig(gait=exp.optimize.artifact,
                                                            output=out_dir / f"{label}.stability.h5"))),
    )
    return run_stages(exp, stages)


def run_stages(exp: Experiment, stages) -> Experiment:
    """Run (stage name, thunk) pairs in order, storing each result on ``exp`` and its time; the
    first that fails is recorded as ``exp.error`` and stops the rest."""
    for stage, work in stages:
        start = time.perf_counter()
        try:
            setattr(exp, stage, work())
        except HzdError as error:
            exp.error = f"{stage}: {error}"
            break
        finally:
            exp.seconds[stage] = time.perf_counter() - start
    return exp


def write_figures(exp: Experiment, out_dir: Path) -> list[Path]:
    """The figures of every artifact an experiment wrote (``hzd plot`` on each), into out_dir."""
    files: list[Path] = []
    for stage in ("fit", "optimize", "simulate", "stability"):
        result = getattr(exp, stage)
        if result is not None and result.artifact is not None:
            files += run_figures(FiguresConfig(artifact=result.artifact, output=out_dir / stage)).files
    exp.figures = files
    return files
