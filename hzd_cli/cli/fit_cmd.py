"""``hzd fit``: canonical walking functions fitted to a subject's outputs."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.fit_config import FitConfig


@stage_command(hzd, "fit", FitConfig, "fit-human", help="""Fit canonical walking functions to a subject's outputs.

Computes the human outputs of one averaged step (Ames Sect. 3, Jiang Sect. II), fits
v t to the velocity-modulating outputs and the CWF (Ames (9)) or ECWF (Zhao (26)) to
the others by the weighted least squares of Ames (11)-(12), prints a table like
Ames Table 1 and writes a 'fit' artifact.""")
def fit(config: FitConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.fit import run_fit

    return run_fit(config)
