"""Options of ``hzd reproduce``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting

#: The papers hzd reproduces (hzd_cli.pipelines.reproduce.papers.PAPERS runs each).
PAPER_NAMES = ("ames2011", "jiang2012", "zhao2016")


@dataclass
class ReproduceConfig:
    """Options of ``hzd reproduce``."""

    paper: str = setting(help="Which paper: ames2011 (Ames 2011, Tables 1-2, Sect. 4 and 6), jiang2012 "
                         "(Jiang et al., Tables II-III) or zhao2016 (Zhao et al., Ex. 13-14, Fig. 5, 10, 11).",
                         positional=True, choices=PAPER_NAMES, metavar="PAPER")
    fast: bool = setting(False, "The fast variant (fewer subjects, combinations and steps), as CI's "
                         "make reproduce-fast runs it.")
    starts: int = setting(3, "Starts of each optimization's multi-start search.")
    output: Path | None = setting(None, "Folder of the report and artifacts [default: out/reproduce/<paper>].",
                                  short="-o", metavar="DIR")
