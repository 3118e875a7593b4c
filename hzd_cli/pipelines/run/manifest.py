"""The skip rule of ``hzd run``: a stage's run key and the manifest of the keys of the stages that ran.

A stage is skipped when its files exist unchanged and were produced from the same run key
(:func:`run_key`): the sha256 of the stage's name, its resolved section, the sha256 of
every file it reads, the package version and the hzd_cli sources
(:mod:`hzd_cli.pipelines.keys`). The keys are kept in ``run-manifest.json``
(:class:`Manifest`), rewritten atomically after each stage. A changed artifact changes
the keys of the stages that read it, so they re-run.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from hzd_cli.io.artifact import sha256_of, write_text_atomic
from hzd_cli.io.json_text import json_text, plain
from hzd_cli.pipelines.keys import code_version, work_key
from hzd_cli.pipelines.run.plan import Job
from hzd_cli.pipelines.stage_options import plain_config

#: Name of the manifest of run keys in the output folder.
MANIFEST = "run-manifest.json"
#: Layout version of the manifest; another version is ignored (everything re-runs).
MANIFEST_FORMAT = 1


def run_key(job: Job) -> str:
    """sha256 of the job's name, resolved section, input files, package version and sources."""
    inputs = {str(p): sha256_of(p) if p.is_file() else "missing" for p in job.reads()}
    return work_key({"stage": job.name, "config": yaml.safe_dump(plain_config(job.config), sort_keys=True),
                     "inputs": inputs, "code": code_version()})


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
        write_text_atomic(self.path, json_text({"format": MANIFEST_FORMAT, "stages": self.entries}, indent=1,
                                               sort_keys=True))


def plain_summary(summary: dict[str, Any]) -> dict[str, Any]:
    """A stage's summary as plain JSON values (arrays as lists, NaN as None, anything else as text)."""
    return plain(summary)
