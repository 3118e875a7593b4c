"""Figures of a simulated walk: outputs against the human data (Ames Fig. 6 left), phase
portraits with the impacts as jumps (Fig. 6 right), joint torques and contact forces.

The functions take plain arrays; :mod:`hzd_cli.stages.figures.walk` reads them from a
``simulate`` artifact.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib import colormaps

from hzd_cli.stages.figures.outputs import grid_columns
from hzd_cli.stages.figures.style import (
    FIRST,
    HUMAN,
    LAST,
    figure_legend,
    markevery,
    new_figure,
    output_label,
    panels,
    paper_style,
    save,
    symbol,
)

#: (line, dashed line) colours of the runs: actual and desired outputs of one step.
RUN_COLOURS = ((FIRST, "#0b2a4d"), (LAST, "#6b3a00"), ("#4a9a4a", "#1d4d1d"))

#: A run of one step: time from the step's start (N,) [s], actual and desired outputs (N, p).
Run = tuple[np.ndarray, np.ndarray, np.ndarray]


@paper_style
def plot_tracking(path: Path, names: list[str], runs: dict[str, Run], *, human: tuple[np.ndarray, np.ndarray] | None,
                  title: str, dpi: int = 150) -> Path:
    """Write actual (solid) and desired (dashed) outputs of some steps against the human data.

    Args:
        path: PNG file to write.
        names: Output names, one panel each (columns of the runs' arrays).
        runs: Label ("step 1") -> (t, actual, desired) with t from the step's start.
        human: (t^H (K,), samples (K, p)) of the human step in the same columns, or None.
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    ncols = grid_columns(len(names))
    fig = new_figure(4.0 * ncols, 2.5 * -(-len(names) // ncols) + 1.0)
    axes = panels(fig, len(names), ncols)
    for j, (ax, name) in enumerate(zip(axes, names)):
        if human is not None:
            ax.plot(human[0], human[1][:, j], "o", ms=3.2, mfc="none", mew=0.9, color=HUMAN,
                    markevery=markevery(human[0].size), label="human data")
        for k, (label, (t, actual, desired)) in enumerate(runs.items()):
            colour, dark = RUN_COLOURS[k % len(RUN_COLOURS)]
            ax.plot(t, actual[:, j], color=colour, lw=3.0 if k == 0 else 1.7, label=f"actual, {label}")
            ax.plot(t, desired[:, j], "--", color=dark, lw=1.0, dashes=(4, 3), zorder=3, label=f"desired, {label}")
        ax.set_title(symbol(name))
        ax.set_xlabel("time from the start of the step [s]")
        ax.set_ylabel(output_label(name))
    fig.suptitle(title)
    figure_legend(fig, axes[0], ncol=3 if ncols == 2 else 5)
    return save(fig, path, dpi)


@paper_style
def plot_phase_portraits(path: Path, names: list[str], angles: list[np.ndarray], rates: list[np.ndarray],
                         steps: list[int], *, title: str, dpi: int = 150) -> Path:
    """Write each coordinate against its rate over all segments; impacts are dashed jumps.

    Args:
        path: PNG file to write.
        names: Coordinate names, one panel each.
        angles: Per domain segment, the coordinates (N_i, k) [rad].
        rates: Per domain segment, their rates (N_i, k) [rad/s].
        steps: Step index of each segment (colours the steps from first to last).
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    ncols = grid_columns(len(names))
    fig = new_figure(3.6 * ncols, 2.8 * -(-len(names) // ncols) + 0.8)
    axes = panels(fig, len(names), ncols)
    cmap, last = colormaps["viridis"], max(max(steps), 1)
    for j, (ax, name) in enumerate(zip(axes, names)):
        for i, (a, r) in enumerate(zip(angles, rates)):
            first_of_step = i == 0 or steps[i] != steps[i - 1]
            ax.plot(a[:, j], r[:, j], color=cmap(0.85 * steps[i] / last), lw=1.4,
                    label=f"step {steps[i] + 1}" if first_of_step and steps[i] in (0, max(steps)) else None)
            if i + 1 < len(angles):
                ax.plot([a[-1, j], angles[i + 1][0, j]], [r[-1, j], rates[i + 1][0, j]], ":", color="0.35", lw=1.0,
                        label="impact (reset)" if i == 0 else None)
        ax.set_title(symbol(name))
        ax.set_xlabel(f"{symbol(name)} [rad]")
        ax.set_ylabel(f"{symbol(name, dot=True)} [rad/s]")
    fig.suptitle(title)
    figure_legend(fig, axes[0], ncol=4)
    return save(fig, path, dpi)


@paper_style
def plot_torques_forces(path: Path, t: np.ndarray, torques: dict[str, np.ndarray], forces: dict[str, np.ndarray], *,
                        limits: dict[str, float] | None = None, domains: list[tuple[float, str]] | None = None,
                        title: str, dpi: int = 150) -> Path:
    """Write the joint torques (top) and the normal contact forces (bottom) over a step.

    Args:
        path: PNG file to write.
        t: Time from the step's start (N,) [s].
        torques: Actuator name -> input (N,) [N m] (NaN where a domain does not use it).
        forces: Contact role -> normal force (N,) [N] (NaN where the contact is not held).
        limits: Actuator name -> torque bound [N m], drawn as dotted lines.
        domains: (start time, name) of each domain of the step, marked when there are several.
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    fig = new_figure(7.5, 5.6)
    top, bottom = fig.subplots(2, 1, sharex=True)
    for name, u in torques.items():
        top.plot(t, u, label=name.replace("_", " "))
    for k, bound in enumerate(sorted({abs(b) for n, b in (limits or {}).items() if n in torques})):
        top.hlines([-bound, bound], t[0], t[-1], colors="0.4", linestyles=":", lw=1.0,
                   label="torque limit" if k == 0 else None)
    top.set_ylabel("torque u [N m]")
    top.set_title("joint torques")
    top.legend(loc="best", ncol=2, frameon=False)
    for role, f in forces.items():
        bottom.plot(t, f, label=role.replace("_", " "))
    bottom.axhline(0.0, color="k", lw=0.8)
    bottom.set_ylabel("normal force $F_z$ [N]")
    bottom.set_xlabel("time from the start of the step [s]")
    bottom.set_title("normal contact forces (negative: the contact pulls on the ground)")
    bottom.legend(loc="best", frameon=False)
    for k, (start, name) in enumerate(domains if domains and len(domains) > 1 else []):
        for ax in (top, bottom):
            if k:
                ax.axvline(start, color="0.5", lw=0.8, ls="--")
        bottom.annotate(name.replace("_", " "), (start, 0.1), xycoords=("data", "axes fraction"), xytext=(3, 0),
                        textcoords="offset points", fontsize=7, color="0.3", ha="left", va="bottom")
    fig.suptitle(title)
    return save(fig, path, dpi)


@paper_style
def plot_com_paths(path: Path, robot: tuple[np.ndarray, np.ndarray], slip: tuple[np.ndarray, np.ndarray], *,
                   title: str, dpi: int = 150) -> Path:
    """Write the robot's centre-of-mass path over its step against the SLIP's (Zhao Fig. 11d).

    Args:
        path: PNG file to write.
        robot, slip: (x (N,), z (N,)) [m] of each path, stance foot at x = 0.
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    fig = new_figure(6.0, 3.6)
    ax = panels(fig, 1, 1)[0]
    ax.plot(slip[0], slip[1], "o", ms=3.2, mfc="none", mew=0.9, color=HUMAN, markevery=markevery(slip[0].size),
            label="SLIP gait (reference)")
    ax.plot(robot[0], robot[1], color=FIRST, lw=2.0, label="robot, simulated step")
    ax.set_xlabel("horizontal CoM position from the stance foot [m]")
    ax.set_ylabel("CoM height [m]")
    ax.set_title(title)
    ax.legend(loc="best")
    return save(fig, path, dpi)
