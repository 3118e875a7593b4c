"""``hzd run CONFIG.yaml``: the whole pipeline from one YAML file, re-running only what changed.

:func:`run_pipeline` plans the run (:mod:`~hzd_cli.pipelines.run.plan`: every section
checked and every job resolved, so that a wrong YAML writes nothing), saves the resolved
configuration as ``run.yaml``, then runs the jobs in order, each skipped when the
manifest says its inputs are unchanged (:mod:`~hzd_cli.pipelines.run.manifest`). A
failing stage stops the run; the files of the stages before it stay, none of its own.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError, HzdError
from hzd_cli.io.artifact import write_text_atomic
from hzd_cli.io.config import load_yaml
from hzd_cli.pipelines.progress import print_stderr
from hzd_cli.pipelines.run.manifest import MANIFEST, Manifest, plain_summary, run_key
from hzd_cli.pipelines.run.plan import RUN_YAML, Job, RunConfig, plan, run_yaml_text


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
    say = progress or print_stderr
    start = time.perf_counter()
    path = Path(config.config)
    run, jobs = plan(load_yaml(path), path, config)
    folder = Path(run.output)
    folder.mkdir(parents=True, exist_ok=True)
    run_yaml = folder / RUN_YAML
    write_text_atomic(run_yaml, run_yaml_text(path, run, jobs))
    manifest = Manifest.load(folder / MANIFEST)
    done = [_run_job(job, f"[{index}/{len(jobs)}] {job.name}", path, manifest, run, say)
            for index, job in enumerate(jobs, start=1)]
    return RunResult(run, done, run_yaml, manifest.path, time.perf_counter() - start)


def _run_job(job: Job, tag: str, file: Path, manifest: Manifest, run: RunConfig,
             say: Callable[[str], None]) -> StageRun:
    """Run one job, or skip it when the manifest holds its key; record what ran in the manifest."""
    t0 = time.perf_counter()
    key = run_key(job)
    if not run.force and manifest.unchanged(job.name, key):
        say(f"{tag}: skipped, inputs unchanged")
        entry = manifest.entries[job.name]
        return StageRun(job.name, "skipped", Path(entry["artifact"]), time.perf_counter() - t0, entry["summary"])
    say(f"{tag} -> {job.artifact}")
    try:
        result = _run_stage(job, file)
    except HzdError:
        manifest.forget(job.name)
        say(f"{tag} failed after {time.perf_counter() - t0:.1f} s; the files of the stages before it are in "
            f"{run.output}")
        raise
    seconds = time.perf_counter() - t0
    summary = plain_summary(result.summary())
    manifest.record(job.name, key, job.artifact, job.writes(result), seconds, summary)
    return StageRun(job.name, "ran", job.artifact, seconds, summary)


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
