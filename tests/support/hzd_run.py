"""Reading the --json summary of `hzd run`."""

from __future__ import annotations


def stage_summary(run_summary: dict, stage: str) -> dict:
    """The --json summary of one stage (``optimize-phzd``, ``simulate``, ...) of an `hzd run` summary."""
    return next(s["summary"] for s in run_summary["stages"] if s["stage"] == stage)
