"""Options of ``hzd export-trajectory``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class ExportConfig:
    """Options of ``hzd export-trajectory``."""

    gait: Path = setting(help="Gait: an 'optimize' (or 'stability') artifact or a gait YAML file.", positional=True,
                         metavar="GAIT")
    rate: float = setting(500.0, "Samples per second [Hz] (the step is sampled evenly, both ends included).")
    format: str = setting("h5", "File format: h5 (the artifact only), csv or yaml (written beside the artifact).",
                          choices=("h5", "csv", "yaml"))
    output: Path | None = setting(None, "File to write [default: out/<gait>.trajectory.<format>]; the artifact is "
                                  "this file with the suffix .h5.", short="-o", metavar="FILE")
