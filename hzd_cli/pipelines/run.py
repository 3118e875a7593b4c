"""``hzd run CONFIG.yaml``: the whole pipeline from one YAML file, re-running only what changed.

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
configuration of the whole run is saved there as ``run.yaml`` (itself a valid run
configuration). A stage is skipped when its files exist unchanged and were produced
from the same run key: the sha256 of the stage's name, its resolved section, the sha256
of every file it reads, the package version and the hzd_cli sources. The keys are kept
in ``run-manifest.json``, rewritten atomically after each stage. A changed artifact
changes the keys of the stages that read it, so they re-run.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import sys
import time
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

import hzd_cli
from hzd_cli import __version__
from hzd_cli.config.schema import as_dict, load_yaml, resolve, section_of, setting
from hzd_cli.errors import ConfigError, HzdError
from hzd_cli.io.artifact import sha256_of, write_text_atomic
from hzd_cli.model.robot_library import robot_yaml_path
from hzd_cli.stages.export import ExportConfig, run_export
from hzd_cli.stages.figures import FIGURES, FiguresConfig, run_figures
from hzd_cli.stages.fit import FitConfig, run_fit
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.prepare_data import PrepareDataConfig, run_prepare_data
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.stability import StabilityConfig, run_stability
from hzd_cli.stages.validate import ValidateConfig, run_validate

#: Name of the manifest of run keys in the output folder.
MANIFEST = "run-manifest.json"
#: Name of the resolved configuration in the output folder.
RUN_YAML = "run.yaml"
#: Layout version of the manifest; another version is ignored (everything re-runs).
MANIFEST_FORMAT = 1


@dataclass
class RunConfig:
    """Options of ``hzd run`` (the YAML's ``run`` section; flags win over it)."""

    config: Path = setting(help="YAML file with one section per stage to run.", positional=True,
                           metavar="CONFIG.yaml")
    output: Path | None = setting(None, "Folder of the artifacts, figures, run.yaml and run-manifest.json "
                                  "[default: the YAML's run.output, else out/run/<config stem>].", short="-o",
                                  metavar="DIR")
    force: bool = setting(False, "Re-run every stage, even those whose inputs are unchanged.")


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
    reserved: Mapping[str, str] = dataclasses.field(default_factory=dict)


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


@dataclass
class StageRun:
    """What happened to one job: ``ran`` or ``skipped``, where, how long, and its summary."""

    stage: str
    status: str
    artifact: Path
    seconds: float
    summary: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"stage": self.stage, "status": self.status, "artifact": str(self.artifact),
                "seconds": self.seconds, "summary": self.summary}


@dataclass
class RunResult:
    """The outcome of ``hzd run``.

    Attributes:
        config: The resolved run options (output folder filled in).
        stages: One entry per job, in the order they ran.
        run_yaml: The saved resolved configuration.
        manifest: The manifest of run keys.
        seconds: Wall-clock time of the whole run [s].
    """

    config: RunConfig
    stages: list[StageRun]
    run_yaml: Path
    manifest: Path
    seconds: float

    @property
    def artifact(self) -> Path | None:
        return self.config.output

    def summary(self) -> dict[str, Any]:
        return {"stage": "run", "config": str(self.config.config), "output": str(self.config.output),
                "run_yaml": str(self.run_yaml), "manifest": str(self.manifest), "seconds": self.seconds,
                "ran": [s.stage for s in self.stages if s.status == "ran"],
                "skipped": [s.stage for s in self.stages if s.status == "skipped"],
                "stages": [s.to_dict() for s in self.stages]}

    def report(self) -> str:
        width = max((len(s.stage) for s in self.stages), default=0) + 2
        lines = []
        for s in self.stages:
            status = f"ran in {s.seconds:.1f} s" if s.status == "ran" else "skipped: inputs unchanged"
            lines.append(f"{s.stage:<{width}}{status:<28}{s.artifact}")
        ran = sum(s.status == "ran" for s in self.stages)
        lines.append(f"{ran} ran, {len(self.stages) - ran} skipped in {self.seconds:.1f} s; resolved config: "
                     f"{self.run_yaml}")
        return "\n".join(lines)


def run_pipeline(config: RunConfig, progress: Callable[[str], None] | None = None) -> RunResult:
    """Run the stages of a run configuration, skipping those whose inputs are unchanged.

    Args:
        config: The run options; ``output`` None takes the YAML's ``run.output``.
        progress: Called with one line as each job starts (default: printed on stderr).

    Raises:
        ConfigError: the YAML is wrong (nothing is written then).
        HzdError: a stage failed; the files of the stages before it stay, none of its own.
    """
    say = progress or _print_stderr
    start = time.perf_counter()
    path = Path(config.config)
    run, jobs = plan(load_yaml(path), path, config)
    folder = Path(run.output)
    folder.mkdir(parents=True, exist_ok=True)
    run_yaml = folder / RUN_YAML
    write_text_atomic(run_yaml, _run_yaml_text(path, run, jobs))
    manifest = Manifest.load(folder / MANIFEST)
    done: list[StageRun] = []
    for index, job in enumerate(jobs, start=1):
        t0 = time.perf_counter()
        key = run_key(job)
        if not run.force and manifest.unchanged(job.name, key):
            say(f"[{index}/{len(jobs)}] {job.name}: skipped, inputs unchanged")
            entry = manifest.entries[job.name]
            done.append(StageRun(job.name, "skipped", Path(entry["artifact"]), time.perf_counter() - t0,
                                 entry["summary"]))
            continue
        say(f"[{index}/{len(jobs)}] {job.name} -> {job.artifact}")
        try:
            result = _run_stage(job, path)
        except HzdError:
            manifest.forget(job.name)
            say(f"[{index}/{len(jobs)}] {job.name} failed after {time.perf_counter() - t0:.1f} s; "
                f"the files of the stages before it are in {folder}")
            raise
        seconds = time.perf_counter() - t0
        summary = json.loads(json.dumps(result.summary(), default=_json_default))
        manifest.record(job.name, key, job.artifact, job.writes(result), seconds, summary)
        done.append(StageRun(job.name, "ran", job.artifact, seconds, summary))
    return RunResult(run, done, run_yaml, manifest.path, time.perf_counter() - start)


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
    folder = Path(run.output)
    chain: dict[str, Path] = {}
    jobs: list[Job] = []
    for stage in STAGES:
        if stage.name in data:
            jobs.append(_stage_job(stage, data, file, folder, chain))
    if FIGURES_SECTION in data:
        jobs += _figure_jobs(data, file, folder, [j for j in jobs if _kind_of(j.name) in FIGURES])
    return run, jobs


def _resolve_run(data: dict[str, Any], file: Path, flags: RunConfig) -> RunConfig:
    """The run's options: defaults, then the ``run`` section, then the command line."""
    values, prefix = section_of(data, RUN_SECTION, file) if RUN_SECTION in data else ({}, "")
    _reject(values, {"config": "the configuration file is the one being read"}, file, RUN_SECTION)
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
    artifact = Path(getattr(config, stage.artifact)).with_suffix(".h5")
    chain[stage.name] = artifact
    if stage.subject and getattr(config, stage.subject) is not None:
        chain["subject"] = Path(getattr(config, stage.subject))
    files = list(dict.fromkeys([*paths.values(), artifact]))
    saved = {k: v for k, v in _plain(config).items() if k.replace("-", "_") not in {*passed, *written}}
    reads = _input_fields(stage.cls, written)
    return Job(stage.name, stage.name, config, stage.run, lambda c=config: _read_files(c, reads),
               lambda result, f=files: f, artifact, saved)


def _passed_in(stage: Stage, values: dict[str, Any], file: Path, folder: Path,
               chain: dict[str, Path]) -> dict[str, Path]:
    """The files the run passes into a stage's options: the artifacts before it and the subject file.

    Raises:
        ConfigError: the section sets an option the run sets, or lacks an input nothing passes in.
    """
    chained = {f: chain[src] for f, src in stage.chained.items() if src in chain}
    _reject(values, {f: f"hzd run sets it to the {stage.chained[f]} artifact ({p}); remove it, or the "
                        f"{stage.chained[f]} section" for f, p in chained.items()}
            | {f: f"hzd run writes this stage's files into its folder ({folder}); remove it and choose the "
                  "folder with 'run: output:' or -o" for f in stage.writes} | dict(stage.reserved), file, stage.name)
    given = {str(k).replace("-", "_") for k in values}
    fields = {f.name: f for f in dataclasses.fields(stage.cls)}
    defaults = {"subject": chain["subject"]} if "subject" in chain and "subject" in fields \
        and "subject" not in given else {}
    for name, source in ({"subject": "prepare-data"} | dict(stage.chained)).items():
        required = name in fields and fields[name].default is dataclasses.MISSING \
            and fields[name].default_factory is dataclasses.MISSING
        if required and name not in {*given, *chained, *defaults}:
            raise ConfigError(f"required option not given: name the file here, or add the '{source}' section "
                              "(hzd run passes its output in)", file=file, key=f"{stage.name}.{name}")
    return chained | defaults


def _figure_jobs(data: dict[str, Any], file: Path, folder: Path, stage_jobs: list[Job]) -> list[Job]:
    """One figures job per artifact that has figures, with the options of the ``figures`` section."""
    values, prefix = section_of(data, FIGURES_SECTION, file)
    reason = "hzd run draws the figures of every artifact it writes into <output>/figures/<stage>/; remove it"
    _reject(values, {"artifact": reason, "output": reason}, file, FIGURES_SECTION)
    base = resolve(FiguresConfig, file_values=values, file=file, prefix=prefix,
                   flags={"artifact": folder, "output": folder})
    saved = {k: v for k, v in _plain(base).items() if k not in ("artifact", "output")}
    jobs = []
    for job in stage_jobs:
        config = dataclasses.replace(base, artifact=job.artifact, output=folder / "figures" / job.name,
                                     gif=base.gif and _kind_of(job.name) == "simulate")
        jobs.append(Job(f"figures/{job.name}", FIGURES_SECTION, config, run_figures,
                        lambda a=job.artifact: [a], lambda result: list(result.files), config.output, saved))
    return jobs


def _kind_of(stage_name: str) -> str:
    return next(s.kind for s in STAGES if s.name == stage_name)


def _reject(values: dict[str, Any], reserved: dict[str, str], file: Path, section: str) -> None:
    """A ConfigError for the first key of a section that the run sets itself."""
    for key in values:
        reason = reserved.get(str(key).replace("-", "_"))
        if reason:
            raise ConfigError(reason, file=file, key=f"{section}.{key}")


def _input_fields(cls: type, written: tuple[str, ...]) -> tuple[str, ...]:
    """Fields of a stage's config naming files it reads: its path options (and ``robot``) but those it writes."""
    hints = typing.get_type_hints(cls)
    paths = {Path, Path | None, list[Path]}
    return tuple(f.name for f in dataclasses.fields(cls)
                 if f.name not in written and (hints[f.name] in paths or f.name == "robot"))


def _read_files(config: Any, fields: tuple[str, ...]) -> list[Path]:
    """The files a stage reads; a robot given by name or file counts with every file of its folder."""
    files: list[Path] = []
    for name in fields:
        value = getattr(config, name)
        if value is None:
            continue
        if name == "robot":
            files += sorted(p for p in robot_yaml_path(value).parent.iterdir() if p.is_file())
        else:
            files += [Path(v) for v in value] if isinstance(value, list) else [Path(value)]
    return files


def _run_stage(job: Job, file: Path) -> Any:
    """Run a job; a stage's ConfigError without a file is re-raised naming the YAML and its section."""
    try:
        return job.run(job.config)
    except ConfigError as error:
        if error.file is not None or not error.key:
            raise
        where = f"key '{error.key}': "
        message = error.message[len(where):] if error.message.startswith(where) else error.message
        raise ConfigError(message, file=file, key=f"{job.section}.{error.key.lstrip('-')}",
                          hint=error.hint) from error


def run_key(job: Job) -> str:
    """sha256 of the job's name, resolved section, input files, package version and sources."""
    inputs = {str(p): sha256_of(p) if p.is_file() else "missing" for p in job.reads()}
    payload = {"stage": job.name, "config": yaml.safe_dump(_plain(job.config), sort_keys=True), "inputs": inputs,
               "version": __version__, "code": code_version()}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    """sha256 of the hzd_cli package's .py sources (read once per process: the code that runs)."""
    root = Path(hzd_cli.__file__).parent
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


@dataclass
class Manifest:
    """Run key, files (with sha256), time and summary of every job that ran, by job name."""

    path: Path
    entries: dict[str, dict[str, Any]]

    @classmethod
    def load(cls, path: Path) -> "Manifest":
        """The manifest at ``path``; a missing, damaged or other-format one is empty."""
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError):
            return cls(path, {})
        if not isinstance(data, dict) or data.get("format") != MANIFEST_FORMAT:
            return cls(path, {})
        return cls(path, dict(data.get("stages", {})))

    def unchanged(self, name: str, key: str) -> bool:
        """True when the job ran with this key and all its files are still there, unchanged."""
        entry = self.entries.get(name)
        if not entry or entry.get("key") != key:
            return False
        return all(Path(p).is_file() and sha256_of(p) == h for p, h in entry.get("files", {}).items())

    def record(self, name: str, key: str, artifact: Path, files: list[Path], seconds: float,
               summary: dict[str, Any]) -> None:
        self.entries[name] = {"key": key, "artifact": str(artifact), "seconds": seconds,
                              "files": {str(p): sha256_of(p) for p in files if Path(p).is_file()},
                              "summary": summary}
        self.save()

    def forget(self, name: str) -> None:
        """Drop a failed job: its entry and the files an earlier run recorded for it."""
        entry = self.entries.pop(name, None) or {}
        for p in map(Path, entry.get("files", {})):
            if p.is_file():
                p.unlink()
        self.save()

    def save(self) -> None:
        write_text_atomic(self.path, json.dumps({"format": MANIFEST_FORMAT, "stages": self.entries}, indent=1,
                                                sort_keys=True, default=_json_default))


def _run_yaml_text(file: Path, run: RunConfig, jobs: list[Job]) -> str:
    """The resolved configuration of the run, itself a valid run configuration."""
    sections: dict[str, Any] = {RUN_SECTION: {"output": str(run.output)}}
    for job in jobs:
        sections.setdefault(job.section, job.saved)
    head = (f"# Resolved configuration of 'hzd run {file}' (hzd {__version__}): every option of every stage.\n"
            "# hzd run sets the rest: each stage's output in this folder, optimize-phzd's fit and the gait of\n"
            "# simulate, stability and export-trajectory from the artifacts of the stages before them.\n")
    return head + yaml.safe_dump(sections, sort_keys=False)


def _plain(config: Any) -> dict[str, Any]:
    """A config as a YAML-safe mapping with dashed keys (paths, also in lists, as strings)."""
    return {k: [str(x) if isinstance(x, Path) else x for x in v] if isinstance(v, list) else v
            for k, v in as_dict(config).items()}


def _json_default(value: Any) -> Any:
    return value.tolist() if hasattr(value, "tolist") else str(value)


def _print_stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)
