"""Options of ``hzd run``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class RunConfig:
    """Options of ``hzd run`` (the YAML's ``run`` section; flags win over it)."""

    config: Path = setting(help="YAML file with one section per stage to run.", positional=True,
                           metavar="CONFIG.yaml")
    output: Path | None = setting(None, "Folder of the artifacts, figures, run.yaml and run-manifest.json "
                                  "[default: the YAML's run.output, else out/run/<config stem>].", short="-o",
                                  metavar="DIR")
    force: bool = setting(False, "Re-run every stage, even those whose inputs are unchanged.")
