"""The plan of ``hzd run CONFIG.yaml``: every section checked and every job resolved before anything runs.

The YAML holds one section per stage to run, named as the stages' sections
(``prepare-data``, ``fit-human``, ``optimize-phzd``, ``simulate``, ``stability``,
``export-trajectory``, ``figures``) with exactly the options of that stage's command,
plus ``run`` for the run's own options (:class:`RunConfig`). A stage runs iff its
section is present. The run chains the stages through their artifacts:

* ``prepare-data`` writes the subject file that ``fit-human`` and ``optimize-phzd`` read
  unless they name a subject;
* ``optimize-phzd`` takes the ``fit-human`` artifact as its ``fit`` and, unless it names
  one, the fit's subject;
* ``simulate``, ``stability`` and ``export-trajectory`` take the ``optimize-phzd``
  artifact as their ``gait``;
* ``validate`` (optional) replays the ``export-trajectory`` artifact in MuJoCo;
* ``figures`` are drawn for every artifact written that has figures, into
  ``<output>/figures/<stage>/``.

Every stage writes into the run's folder (``<output>/<stage>.h5``); the resolved
configuration of the whole run is saved there as ``run.yaml`` (:func:`run_yaml_text`,
itself a valid run configuration).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from hzd_cli import __version__
from hzd_cli.errors import ConfigError
from hzd_cli.io.config import is_required, resolve, section_of
from hzd_cli.io.path_checks import check_paths
from hzd_cli.pipelines.run.config import RunConfig
from hzd_cli.pipelines.run.stages_table import (
    FIGURES_SECTION,
    RUN_SECTION,
    SECTIONS,
    STAGES,
    Stage,
    kind_of,
)
from hzd_cli.pipelines.stage_options import input_files, plain_config, reject_reserved
from hzd_cli.stages.figures.plot import FIGURES, FiguresConfig, run_figures

#: Name of the resolved configuration in the output folder.
RUN_YAML = "run.yaml"


@dataclass
class Job:
    """One unit of work of a run: a stage, or the figures of one artifact.

    Attributes:
        name: Its name in the manifest and the report (``simulate``, ``figures/simulate``).
        section: The YAML section its options come from.
        config: Its resolved configuration.
        run: The stage function.
        reads: Files it reads (hashed into the run key when it is about to run).
        writes: The result -> the files it wrote.
        artifact: What the report shows: the artifact (or the figures' folder).
        saved: Its section as saved in run.yaml (the options the run does not set).
    """

    name: str
    section: str
    config: Any
    run: Callable[[Any], Any]
    reads: Callable[[], list[Path]]
    writes: Callable[[Any], list[Path]]
    artifact: Path
    saved: dict[str, Any]


def plan(data: dict[str, Any], file: Path, flags: RunConfig) -> tuple[RunConfig, list[Job]]:
    """Validate every section and resolve every job's configuration, before anything runs.

    Args:
        data: The YAML mapping.
        file: The YAML file (for error messages).
        flags: Run options given on the command line (win over the ``run`` section).
    """
    unknown = [k for k in data if k not in SECTIONS]
    if unknown:
        raise ConfigError(f"not a section of hzd run; its sections are: {', '.join(SECTIONS)}", file=file,
                          key=str(unknown[0]))
    if not any(s.name in data for s in STAGES):
        raise ConfigError("no stage section, nothing to run", file=file,
                          hint="add the sections of the stages to run, e.g. 'fit-human:' and 'optimize-phzd:'")
    run = _resolve_run(data, file, flags)
    check_paths(run, RUN_SECTION)
    folder = Path(run.output)
    chain: dict[str, Path] = {}
    jobs: list[Job] = []
    for stage in STAGES:
        if stage.name in data:
            jobs.append(_stage_job(stage, data, file, folder, chain))
    if FIGURES_SECTION in data:
        jobs += _figure_jobs(data, file, folder, [j for j in jobs if kind_of(j.name) in FIGURES])
    return run, jobs


def _resolve_run(data: dict[str, Any], file: Path, flags: RunConfig) -> RunConfig:
    """The run's options: defaults, then the ``run`` section, then the command line."""
    values, prefix = section_of(data, RUN_SECTION, file) if RUN_SECTION in data else ({}, "")
    reject_reserved(values, {"config": "the configuration file is the one being read"}, file, f"{RUN_SECTION}.")
    given = {"config": flags.config} | ({"output": flags.output} if flags.output is not None else {}) \
        | ({"force": True} if flags.force else {})
    run = resolve(RunConfig, file_values=values, file=file, prefix=prefix, flags=given)
    if run.output is None:
        run = dataclasses.replace(run, output=Path("out") / "run" / Path(flags.config).stem)
    return run


def _stage_job(stage: Stage, data: dict[str, Any], file: Path, folder: Path, chain: dict[str, Path]) -> Job:
    """Resolve one stage's section into a job; record what it passes on in ``chain``."""
    values, prefix = section_of(data, stage.name, file)
    passed = _passed_in(stage, values, file, folder, chain)
    written = tuple(stage.writes)
    config = resolve(stage.cls, file_values=values, file=file, prefix=prefix,
                     flags=passed | {f: folder for f in written})
    paths = {f: path_of(config, folder) for f, path_of in stage.writes.items()}
    config = dataclasses.replace(config, **paths)
    check_paths(config, stage.name, [("the run's YAML", file)], not_yet_written=passed)
    artifact = Path(getattr(config, stage.artifact)).with_suffix(".h5")
    chain[stage.name] = artifact
    if stage.subject and getattr(config, stage.subject) is not None:
        chain["subject"] = Path(getattr(config, stage.subject))
    files = list(dict.fromkeys([*paths.values(), artifact]))
    saved = {k: v for k, v in plain_config(config).items() if k.replace("-", "_") not in {*passed, *written}}
    return Job(stage.name, stage.name, config, stage.run, lambda c=config: input_files(c, written),
               lambda result, f=files: f, artifact, saved)


def _passed_in(stage: Stage, values: dict[str, Any], file: Path, folder: Path,
               chain: dict[str, Path]) -> dict[str, Path]:
    """The files the run passes into a stage's options: the artifacts before it and the subject file.

    Raises:
        ConfigError: the section sets an option the run sets, or lacks an input nothing passes in.
    """
    chained = {f: chain[src] for f, src in stage.chained.items() if src in chain}
    reject_reserved(values, {f: f"hzd run sets it to the {stage.chained[f]} artifact ({p}); remove it, or the "
                                f"{stage.chained[f]} section" for f, p in chained.items()}
                    | {f: f"hzd run writes this stage's files into its folder ({folder}); remove it and choose the "
                          "folder with 'run: output:' or -o" for f in stage.writes} | dict(stage.reserved), file,
                    f"{stage.name}.")
    given = {str(k).replace("-", "_") for k in values}
    fields = {f.name: f for f in dataclasses.fields(stage.cls)}
    defaults = {"subject": chain["subject"]} if "subject" in chain and "subject" in fields \
        and "subject" not in given else {}
    for name, source in ({"subject": "prepare-data"} | dict(stage.chained)).items():
        required = name in fields and is_required(fields[name])
        if required and name not in {*given, *chained, *defaults}:
            raise ConfigError(f"required option not given: name the file here, or add the '{source}' section "
                              "(hzd run passes its output in)", file=file, key=f"{stage.name}.{name}")
    return chained | defaults


def _figure_jobs(data: dict[str, Any], file: Path, folder: Path, stage_jobs: list[Job]) -> list[Job]:
    """One figures job per artifact that has figures, with the options of the ``figures`` section."""
    values, prefix = section_of(data, FIGURES_SECTION, file)
    reason = "hzd run draws the figures of every artifact it writes into <output>/figures/<stage>/; remove it"
    reject_reserved(values, {"artifact": reason, "output": reason}, file, f"{FIGURES_SECTION}.")
    base = resolve(FiguresConfig, file_values=values, file=file, prefix=prefix,
                   flags={"artifact": folder, "output": folder})
    saved = {k: v for k, v in plain_config(base).items() if k not in ("artifact", "output")}
    jobs = []
    for job in stage_jobs:
        config = dataclasses.replace(base, artifact=job.artifact, output=folder / "figures" / job.name,
                                     gif=base.gif and kind_of(job.name) == "simulate")
        jobs.append(Job(f"figures/{job.name}", FIGURES_SECTION, config, run_figures,
                        lambda a=job.artifact: [a], lambda result: list(result.files), config.output, saved))
    return jobs


def run_yaml_text(file: Path, run: RunConfig, jobs: list[Job]) -> str:
    """The resolved configuration of the run, itself a valid run configuration."""
    sections: dict[str, Any] = {RUN_SECTION: {"output": str(run.output)}}
    for job in jobs:
        sections.setdefault(job.section, job.saved)
    head = (f"# Resolved configuration of 'hzd run {file}' (hzd {__version__}): every option of every stage.\n"
            "# hzd run sets the rest: each stage's output in this folder, optimize-phzd's fit and the gait of\n"
            "# simulate, stability and export-trajectory from the artifacts of the stages before them.\n")
    return head + yaml.safe_dump(sections, sort_keys=False)
