"""``hzd reproduce``: a paper's experiments with its numbers side by side with ours."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.pipelines.reproduce.config import ReproduceConfig


@stage_command(hzd, "reproduce", ReproduceConfig, "reproduce", help="""Reproduce a paper's experiments on the shipped subjects.

ames2011: CWF fits (Table 1), PHZD optimization (Table 2) and stable gaits for every
shipped subject (Sect. 6), the published parameters checked on the published robots,
walking without HZD (Sect. 4), the under-actuated ankle. jiang2012: the seven outputs
(Table II) and the six output combinations ranked by cost (Table III). Writes
report.md (Markdown, the papers' numbers beside ours) and every artifact; exits non-zero
when a reproduced number lies outside the tolerance stated for it (the report's checks).""")
def reproduce(config: ReproduceConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.pipelines.reproduce.papers import run_reproduce

    return run_reproduce(config)
