"""Options of ``hzd plot``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class FiguresConfig:
    """Options of ``hzd plot``."""

    artifact: Path = setting(help="Artifact of hzd fit, optimize, simulate or stability.", positional=True,
                             metavar="ARTIFACT")
    output: Path | None = setting(None, "Folder of the figures [default: out/figures/<artifact stem>/].",
                                  short="-o", metavar="DIR")
    gif: bool = setting(False, "Also write an animated GIF of all simulated steps (simulate artifacts).")
    dpi: int = setting(150, "Resolution of the PNG files [dots per inch].")
