"""The shared look of hzd's figures: paper-style axes, output labels in the papers' notation.

Figures are built on :class:`matplotlib.figure.Figure` directly (no pyplot, no global
state, no screen needed): the Agg canvas renders them to PNG. Every public figure
function is wrapped in :func:`paper_style`, which applies the style's rcParams while
its artists are made and saved.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from hzd_cli.io.atomic_file import atomic_path
from hzd_cli.model.outputs.definitions import OUTPUTS

#: Colours of the leg roles and of the data layers, used by every figure.
STANCE, SWING, BODY = "#1f5fa8", "#c8402a", "#333333"
HUMAN, FIRST, LAST = "#8c8c8c", "#1f5fa8", "#e08a1e"

RC = {"font.size": 9, "axes.titlesize": 9.5, "axes.labelsize": 9, "legend.fontsize": 8.5,
      "figure.titlesize": 11, "xtick.labelsize": 8, "ytick.labelsize": 8, "axes.grid": True,
      "grid.alpha": 0.3, "grid.linewidth": 0.6, "axes.spines.top": False, "axes.spines.right": False,
      "lines.linewidth": 1.6, "savefig.facecolor": "white", "mathtext.fontset": "dejavusans"}

F = TypeVar("F", bound=Callable)


def paper_style(fn: F) -> F:
    """Run a figure function with the paper style's rcParams."""

    @functools.wraps(fn)
    def wrapped(*args, **kwargs):
        with mpl.rc_context(RC):
            return fn(*args, **kwargs)

    return wrapped  # type: ignore[return-value]


def new_figure(width: float, height: float) -> Figure:
    """A figure of ``width`` x ``height`` inches with constrained layout."""
    return Figure(figsize=(width, height), layout="constrained")


def panels(fig: Figure, n: int, ncols: int) -> list[Axes]:
    """``n`` axes on a grid of ``ncols`` columns (unused cells left empty)."""
    ncols = min(ncols, n)
    grid = fig.add_gridspec(-(-n // ncols), ncols)
    return [fig.add_subplot(grid[k // ncols, k % ncols]) for k in range(n)]


def save(fig: Figure, path: Path, dpi: int) -> Path:
    """Write the figure as PNG (creating the folder; complete or not at all) and return the path."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    return path


def symbol(name: str, dot: bool = False) -> str:
    """An output name in the papers' notation: theta_sk -> $\\theta_{sk}$, p_hip_lin ->
    $\\delta p_{hip}$ (Jiang's linearized outputs); with ``dot`` its rate ($\\dot\\theta_{sk}$).
    Other names (robot coordinates) are returned with spaces for underscores."""
    if name not in OUTPUTS:
        return ("d/dt " if dot else "") + name.replace("_", " ")
    linear = name.endswith("_lin")
    base, _, sub = (name[:-4] if linear else name).partition("_")
    base = {"theta": r"\theta"}.get(base, base)
    text = (rf"\dot{{{base}}}" if dot else base) + (r"_{\mathrm{" + sub.replace("_", r"\_") + "}}" if sub else "")
    return "$" + (r"\delta " if linear else "") + text + "$"


def unit(name: str) -> str:
    """Unit of an output for an axis label ('-' for dimensionless)."""
    u = OUTPUTS[name].unit if name in OUTPUTS else "rad"
    return "-" if u == "1" else u


def output_label(name: str) -> str:
    """Axis label of an output: symbol and unit."""
    return f"{symbol(name)} [{unit(name)}]"


def markevery(n: int, markers: int = 26) -> int:
    """Stride that shows about ``markers`` markers on a curve of ``n`` samples."""
    return max(1, int(np.ceil(n / markers)))


def figure_legend(fig: Figure, ax: Axes, ncol: int = 4) -> None:
    """One legend for the whole figure, below the panels, from the handles of ``ax``."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=min(ncol, len(handles)), frameon=False)
