"""The stages ``hzd run`` drives, in the order they run, and how it chains them.

One :class:`Stage` per YAML section: the stage's configuration dataclass and function,
the kind of artifact it writes (which selects its figures), the options the run passes in
from the artifacts of the stages before it, and the files the run has it write into the
output folder. A table rather than code per stage, so that adding a stage to ``hzd run``
is one row here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hzd_cli.stages.export import ExportConfig, run_export
from hzd_cli.stages.fit import FitConfig, run_fit
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.prepare_data import PrepareDataConfig, run_prepare_data
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.stability import StabilityConfig, run_stability
from hzd_cli.stages.validate import ValidateConfig, run_validate


@dataclass(frozen=True)
class Stage:
    """How ``hzd run`` drives one stage.

    Attributes:
        name: The stage's name and YAML section.
        cls: Its configuration dataclass.
        run: The stage function, ``run(config) -> result``.
        kind: Kind of the artifact it writes (selects its figures).
        chained: Field -> stage whose artifact the run passes in, when that stage runs too.
        writes: Field -> (resolved config, output folder -> file): the files the run has it write.
        artifact: Field holding the file the artifact path derives from (its suffix becomes .h5).
        subject: Field holding the subject file the stages after this one read, if any.
        reserved: Field -> why a run section may not set it.
    """

    name: str
    cls: type
    run: Callable[[Any], Any]
    kind: str
    chained: Mapping[str, str]
    writes: Mapping[str, Callable[[Any, Path], Path]]
    artifact: str = "output"
    subject: str | None = None
    reserved: Mapping[str, str] = field(default_factory=dict)


def _h5(name: str) -> dict[str, Callable[[Any, Path], Path]]:
    return {"output": lambda config, folder: folder / f"{name}.h5"}


#: The stages in the order they run.
STAGES: tuple[Stage, ...] = (
    Stage("prepare-data", PrepareDataConfig, run_prepare_data, "prepare-data", {},
          {"output": lambda c, d: d / f"{c.subject_name or 'subject'}.csv",
           "artifact": lambda c, d: d / "prepare-data.h5"}, artifact="artifact", subject="output"),
    Stage("fit-human", FitConfig, run_fit, "fit", {}, _h5("fit-human"), subject="subject"),
    Stage("optimize-phzd", OptimizeConfig, run_optimize, "optimize", {"fit": "fit-human"}, _h5("optimize-phzd"),
          subject="subject"),
    Stage("simulate", SimulateConfig, run_simulate, "simulate", {"gait": "optimize-phzd"}, _h5("simulate")),
    Stage("stability", StabilityConfig, run_stability, "stability", {"gait": "optimize-phzd"}, _h5("stability")),
    Stage("export-trajectory", ExportConfig, run_export, "trajectory", {"gait": "optimize-phzd"},
          {"output": lambda c, d: d / f"export-trajectory.{c.format}"}),
    Stage("validate", ValidateConfig, run_validate, "validation", {"source": "export-trajectory"}, _h5("validate"),
          reserved={"video": "hzd run renders no animation (it needs OpenGL); run hzd validate --video FILE"}),
)
#: Section of the figures and section of the run's own options.
FIGURES_SECTION, RUN_SECTION = "figures", "run"
#: Every section a run configuration may hold.
SECTIONS = tuple(s.name for s in STAGES) + (FIGURES_SECTION, RUN_SECTION)


def kind_of(stage_name: str) -> str:
    """The artifact kind of a stage, by its name."""
    return next(s.kind for s in STAGES if s.name == stage_name)
