"""Options of ``hzd fit``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class FitConfig:
    """Options of ``hzd fit``."""

    subject: Path = setting(help="Subject file (data/subjectN.csv) with one averaged step.",
                            positional=True, metavar="SUBJECT.csv")
    outputs: str = setting("all", "Outputs to fit: 'all' (Jiang's seven candidates), a combination "
                           "Y1..Y6 (Jiang Table III), or names separated by commas.")
    function: str = setting("cwf", "Walking function of the position outputs: the CWF of Ames (9) or the "
                            "ECWF of Zhao (26).", choices=("cwf", "ecwf"))
    seed: int = setting(0, "Seed of the random starts of the multi-start fit (same seed, same result).")
    starts: int = setting(8, "Local refinements per output (best grid points plus random starts).")
    output: Path | None = setting(None, "Artifact to write [default: out/<subject>.fit.h5].", short="-o",
                                  metavar="FILE")
