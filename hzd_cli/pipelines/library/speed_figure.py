"""The figure of ``hzd library``: cost (11) and max |eigenvalue| of a library's gaits against speed.

One line per family (:mod:`~hzd_cli.pipelines.library.families`), its best gait per speed,
coloured by output combination; unstable gaits as crosses, the Poincare stability bound
|lambda| = 1 as a line, and the gait picked for ``--speed`` as a star, so that a
library's stable speed range and where its gaits lose stability read at a glance.
"""

from __future__ import annotations

import math
from pathlib import Path

from matplotlib.axes import Axes

from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.families import best_per_speed, families_of
from hzd_cli.pipelines.library.selection import Selection
from hzd_cli.stages.figures.style import new_figure, paper_style, save


@paper_style
def speed_figure(entries: list[Entry], path: Path, dpi: int, selection: Selection | None = None) -> Path:
    """Cost (11) and max |eigenvalue| against hip velocity, one line per family, coloured by combination."""
    fig = new_figure(8.0, 3.4)
    cost_ax, eig_ax = fig.subplots(1, 2)
    combos = sorted({str(e.options["outputs"]) for e in entries})
    colours = {c: f"C{k % 10}" for k, c in enumerate(combos)}
    for members in families_of(entries).values():
        _plot_family(cost_ax, eig_ax, members, colours[str(members[0].options["outputs"])])
    if selection is not None:
        _mark_selection(cost_ax, eig_ax, selection)
    eig_ax.axhline(1.0, color="#c8402a", lw=0.8)
    eig_ax.set_yscale("log")
    cost_ax.set(xlabel="hip velocity $v_{hip}$ [m/s]", ylabel="cost (11)", title="cost of the stable gaits")
    eig_ax.set(xlabel="hip velocity $v_{hip}$ [m/s]", ylabel=r"max $|\lambda|$",
               title="largest Poincare eigenvalue (1: unstable)")
    for c in combos:
        cost_ax.plot([], [], "o-", color=colours[c], ms=3, lw=0.8, label=c)
    cost_ax.legend(loc="best", ncols=min(3, len(combos)))
    return save(fig, path, dpi)


def _plot_family(cost_ax: Axes, eig_ax: Axes, members: list[Entry], colour: str) -> None:
    """A family's best gait per speed: the stable ones as a line, the unstable ones as crosses."""
    best = sorted((e for e in best_per_speed(members).values() if math.isfinite(e.v_hip)), key=lambda e: e.v_hip)
    ok = [e for e in best if e.stable]
    for ax, attr in ((cost_ax, "cost"), (eig_ax, "max_magnitude")):
        ax.plot([e.v_hip for e in ok], [getattr(e, attr) for e in ok], "o-", color=colour, ms=3, lw=0.8,
                alpha=0.7)
        bad = [e for e in best if e.status == "unstable"]
        ax.plot([e.v_hip for e in bad], [getattr(e, attr) for e in bad], "x", color="#c8402a", ms=6)


def _mark_selection(cost_ax: Axes, eig_ax: Axes, selection: Selection) -> None:
    """The requested speed as a dashed line, the picked gait's max |eigenvalue| as a star."""
    cost_ax.axvline(selection.speed, color="#333333", ls="--", lw=0.8)
    eig_ax.axvline(selection.speed, color="#333333", ls="--", lw=0.8)
    eig_ax.plot([selection.speed], [selection.max_magnitude], "*", color="#333333", ms=11,
                label=f"{selection.kind} gait")
    eig_ax.legend(loc="lower right")
