"""``hzd reproduce PAPER``: run a paper's experiments and write its report beside the artifacts."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hzd_cli.pipelines.reproduce.ames2011 import reproduce_ames2011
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
    out = config.output or Path("out") / "reproduce" / (config.paper + ("-fast" if config.fast else ""))
    start = time.perf_counter()
    text, numbers = PAPERS[config.paper](out, fast=config.fast, starts=config.starts)
    path = out / "report.md"
    path.write_text(text)
    return ReproduceResult(config.paper, path, numbers, time.perf_counter() - start, text)
