"""``hzd library LIBRARY.h5``: the summary of a gait library; with --speed, a checked gait for that speed."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.pipelines.library.config import LibraryConfig


@stage_command(hzd, "library", LibraryConfig, "library", help="""Summarize a gait library and pick a gait for a speed.

Prints the counts per status and a table (one row per family of gaits, i.e. the
items that differ only in speed, seed and starts; one column per speed: cost (11)
and max |eigenvalue| of the best stable gait, else the item's status) and draws
cost and max |eigenvalue| against hip velocity (library.png). With --speed V:
the stable gait at V if the library has one; else the walking-function parameters
interpolated linearly between the two stable neighbours of one family that
bracket V, checked by the stability stage (a gait whose check fails is not
given); else the nearest stable gait. The gait is written as a gait YAML for
hzd simulate, hzd stability and hzd export-trajectory.""")
def library(config: LibraryConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.pipelines.library.command import run_library

    return run_library(config)
