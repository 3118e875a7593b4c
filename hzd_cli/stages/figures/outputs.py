"""Human output data against walking functions, one panel per output (Ames Fig. 3 and 5)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.human.subject import Subject
from hzd_cli.stages.figures.style import (
    FIRST,
    HUMAN,
    figure_legend,
    markevery,
    new_figure,
    output_label,
    panels,
    paper_style,
    save,
    symbol,
)

#: Legend entry of the SD band: the subject file has SDs of its joint angles only.
SD_LABEL = r"human $\pm$1 SD (joint-angle outputs only)"


def angle_sd(subject: Subject, names: list[str]) -> dict[str, np.ndarray]:
    """SD over the steps of the outputs that are single joint angles of the subject file
    (theta_sk, theta_nsk, theta_hip, theta_sf); the others have none."""
    return {n: subject.sd[n] for n in names if n in subject.sd and n in subject.angles}


def grid_columns(n: int) -> int:
    """Columns of a grid of ``n`` panels: two for up to four, else four."""
    return 2 if n <= 4 else 4


@paper_style
def plot_output_fits(path: Path, t: np.ndarray, data: dict[str, np.ndarray], curves: dict[str, np.ndarray],
                     correlations: dict[str, float], *, title: str, curve_label: str,
                     sd: dict[str, np.ndarray] | None = None, dpi: int = 150) -> Path:
    """Write the figure of human data (markers) and walking functions (lines).

    Args:
        path: PNG file to write.
        t: Sample times of the human step (K,) [s].
        data: Output name -> human samples (K,), in panel order.
        curves: Output name -> walking function at ``t`` (K,).
        correlations: Output name -> correlation of curve and data (shown in the panel title).
        title: Figure title.
        curve_label: Legend entry of the lines ("CWF fit", "PHZD walking function").
        sd: Output name -> standard deviation of the human samples (K,), where known.
        dpi: Resolution [dots per inch].
    """
    names = list(data)
    ncols = grid_columns(len(names))
    nrows = -(-len(names) // ncols)
    fig = new_figure(2.9 * ncols if ncols > 2 else 4.0 * ncols, 2.4 * nrows + 0.9)
    axes = panels(fig, len(names), ncols)
    for ax, name in zip(axes, names):
        if sd and name in sd:
            ax.fill_between(t, data[name] - sd[name], data[name] + sd[name], color=HUMAN, alpha=0.22, lw=0,
                            label=SD_LABEL)
        ax.plot(t, data[name], "o", ms=3.2, mfc="none", mew=0.9, color=HUMAN, markevery=markevery(t.size),
                label="human data")
        ax.plot(t, curves[name], color=FIRST, label=curve_label)
        ax.set_title(f"{symbol(name)}    cor. = {correlations[name]:.4f}")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel(output_label(name))
    fig.suptitle(title)
    figure_legend(fig, max(axes, key=lambda a: len(a.get_legend_handles_labels()[0])), ncol=3)
    return save(fig, path, dpi)
