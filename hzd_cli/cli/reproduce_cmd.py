"""``hzd reproduce``: a paper's experiments with its numbers side by side with ours."""

from hzd_cli.cli.command import stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.pipelines.reproduce.papers import ReproduceConfig, run_reproduce

stage_command(hzd, "reproduce", ReproduceConfig, "reproduce", help="""Reproduce a paper's experiments on the shipped subjects.

ames2011: CWF fits (Table 1), PHZD optimization (Table 2) and stable gaits for every
shipped subject (Sect. 6), the published parameters checked on the published robots,
walking without HZD (Sect. 4), the under-actuated ankle. jiang2012: the seven outputs
(Table II) and the six output combinations ranked by cost (Table III). Writes
report.md (Markdown, the papers' numbers beside ours) and every artifact.""")(run_reproduce)
