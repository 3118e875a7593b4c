"""Options of ``hzd sweep``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class SweepConfig:
    """Options of ``hzd sweep`` (the YAML's scalar keys; flags win over them)."""

    config: Path = setting(help="YAML file with the base experiment and the axes of the sweep.", positional=True,
                           metavar="CONFIG.yaml")
    scheduler: str | None = setting(None, "Address of a running Dask scheduler (tcp://HOST:PORT) to submit the "
                                    "items to [default: start a local cluster and stop it at the end].",
                                    metavar="ADDRESS")
    workers: int | None = setting(None, "Worker processes of the local cluster (one thread each) [default: one "
                                  "per core].", metavar="N")
    output: Path | None = setting(None, "The library [default: the YAML's output, else out/sweep/<config "
                                  "stem>.h5]; an existing one is resumed.", short="-o", metavar="LIBRARY.h5")
