"""``hzd plot``: the papers' figures from an artifact."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.figures.plot_config import FiguresConfig


@stage_command(hzd, "plot", FiguresConfig, "figures", help="""Figures of an artifact, as PNG files.

A 'fit' artifact gives the human outputs with the fitted walking functions (Ames Fig. 3;
+-1 SD of the joint-angle outputs when the subject file is unchanged); an 'optimize'
artifact the PHZD-constrained walking functions against the human data (Fig. 5); a
'simulate' artifact the actual and desired outputs over the first and last step against
the human data, the phase portraits with the impacts, tiles of the last step and its
torques and normal forces (Fig. 6), plus with --gif an animation of all steps; a
'stability' artifact the Poincare eigenvalues with the unit circle (Fig. 7 (a)).
Prints one line per file written.""")
def plot(config: FiguresConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.figures.plot import run_figures

    return run_figures(config)
