"""``hzd reproduce PAPER``: run a paper's experiments and write its report beside the artifacts."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hzd_cli.errors import HzdError
from hzd_cli.io.artifact import write_text_atomic
from hzd_cli.pipelines.reproduce.ames2011 import reproduce_ames2011
from hzd_cli.pipelines.reproduce.checks import checks_section, missed_message
from hzd_cli.pipelines.reproduce.config import PAPER_NAMES, ReproduceConfig
from hzd_cli.pipelines.reproduce.jiang2012 import reproduce_jiang2012
from hzd_cli.pipelines.reproduce.zhao2016 import reproduce_zhao2016

PAPERS = dict(zip(PAPER_NAMES, (reproduce_ames2011, reproduce_jiang2012, reproduce_zhao2016), strict=True))


@dataclass
class ReproduceResult:
    """The report's path, its key numbers and the time taken."""

    paper: str
    report_path: Path
    numbers: dict[str, Any]
    seconds: float
    text: str = field(repr=False, default="")

    def summary(self) -> dict[str, Any]:
        return {"stage": "reproduce", "paper": self.paper, "report": str(self.report_path), "seconds": self.seconds,
                **self.numbers}

    def report(self) -> str:
        return f"{self.paper}: report written to {self.report_path} ({self.seconds:.1f} s)\n{self.numbers}"


def run_reproduce(config: ReproduceConfig) -> ReproduceResult:
    """Run a paper's experiments and write ``report.md`` with its checks beside the artifacts.

    Raises:
        HzdError: after writing the report, if a reproduced number lies outside its stated
            tolerance (:mod:`~hzd_cli.pipelines.reproduce.checks`); the message names each one.
    """
    out = config.output or Path("out") / "reproduce" / (config.paper + ("-fast" if config.fast else ""))
    start = time.perf_counter()
    text, numbers, checks = PAPERS[config.paper](out, fast=config.fast, starts=config.starts)
    text += "\n" + checks_section(checks) + "\n"
    path = out / "report.md"
    write_text_atomic(path, text)
    missed = missed_message(checks)
    if missed is not None:
        raise HzdError(missed, hint=f"every check and the numbers beside the paper's: {path}")
    numbers = numbers | {"checks": [c.summary() for c in checks]}
    return ReproduceResult(config.paper, path, numbers, time.perf_counter() - start, text)
