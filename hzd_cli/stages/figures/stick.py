"""Stick figures of the robot: tiles of one step (Ames Fig. 6 bottom) and an animated GIF.

The robot is drawn from the world positions of its point roles: one line per segment of
its YAML (``stance_thigh: [hip, stance_knee]`` ...) and a triangle ankle-heel-toe per
foot; the stance leg (roles ``stance_*``) and the swing leg (``swing_*``) in two colours,
the rest (torso) in a third.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.lines import Line2D

from hzd_cli.io.atomic_file import atomic_path
from hzd_cli.model.robot.description import RobotDescription
from hzd_cli.stages.figures.style import (
    BODY,
    STANCE,
    SWING,
    new_figure,
    paper_style,
    save,
)

#: A line of the stick figure: two point roles and a colour.
Link = tuple[str, str, str]


def role_colour(role: str) -> str:
    return STANCE if role.startswith("stance") else SWING if role.startswith("swing") else BODY


def stick_links(description: RobotDescription) -> list[Link]:
    """The lines that draw a robot: its segments, and each foot as ankle-heel-toe."""
    links = [(a, b, role_colour(name)) for name, (a, b) in description.segments.items()]
    for name, (heel, toe) in description.feet.items():
        ankle = f"{name.split('_')[0]}_ankle"
        corners = [ankle, heel, toe, ankle] if ankle in description.points else [heel, toe]
        links += [(a, b, role_colour(name)) for a, b in zip(corners, corners[1:])]
    return links


def _extent(frames: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Per frame, the smallest and largest x of all points (F,) [m]."""
    xs = np.stack([p[:, 0] for p in frames.values()], axis=1)
    return xs.min(axis=1), xs.max(axis=1)


@paper_style
def plot_stick_tiles(path: Path, times: np.ndarray, frames: dict[str, np.ndarray], links: list[Link], *,
                     title: str, dpi: int = 150) -> Path:
    """Write snapshots of a step side by side, each shifted forward beyond its world x.

    Args:
        path: PNG file to write.
        times: Time of each snapshot from the step's start (F,) [s].
        frames: Point role -> world (x, z) at each snapshot (F, 2) [m].
        links: Lines to draw (:func:`stick_links`).
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    lo, hi = _extent(frames)
    spacing = 0.55 * float(np.mean(hi - lo))  # extra shift per tile: the legs of neighbours overlap a little
    shift = spacing * np.arange(times.size)
    left, right = float(lo[0]) - 0.05, float(hi[-1] + shift[-1]) + 0.05
    height = float(max(p[:, 1].max() for p in frames.values()))
    bottom, top = -0.16 * height, 1.08 * height
    fig = new_figure(float(np.clip(1.1 + 2.3 * (right - left) / (top - bottom), 6.0, 14.0)), 3.4)
    ax = fig.add_subplot()
    for k in range(times.size):
        _draw(ax, {r: p[k] + [shift[k], 0.0] for r, p in frames.items()}, links)
        ax.text(0.5 * (lo[k] + hi[k]) + shift[k], -0.06 * height, f"{times[k]:.2f} s", ha="center", va="top",
                fontsize=7, color="0.3")
    ax.axhline(0.0, color="k", lw=1.2)
    ax.set_xlim(left, right)
    ax.set_ylim(bottom, top)
    ax.set_aspect("equal")
    ax.grid(False)
    ax.set_yticks([0.0, round(height, 2)])
    ax.set_xlabel(f"x [m]: world position, each tile shifted {spacing:.2f} m further than the one before")
    ax.set_ylabel("z [m]")
    ax.legend(handles=_legend_handles(links), loc="lower right", bbox_to_anchor=(1.0, 1.0), frameon=False, ncol=3,
              fontsize=7.5)
    fig.suptitle(title)
    return save(fig, path, dpi)


def _draw(ax, points: dict[str, np.ndarray], links: list[Link]) -> list:
    artists = [ax.plot(*zip(points[a], points[b]), color=c, lw=2.2, solid_capstyle="round")[0] for a, b, c in links]
    if "hip" in points:
        artists += ax.plot(*points["hip"], "o", color=BODY, ms=5.5)
    return artists


def _legend_handles(links: list[Link]) -> list[Line2D]:
    names = {STANCE: "stance leg", SWING: "swing leg", BODY: "torso"}
    used = [c for c in names if any(link[2] == c for link in links)]
    return [Line2D([], [], color=c, lw=2.2, label=names[c]) for c in used]


@paper_style
def write_gif(path: Path, times: np.ndarray, frames: dict[str, np.ndarray], links: list[Link], *, steps: np.ndarray,
              title: str, fps: float, dpi: int = 100) -> Path:
    """Write an animated GIF of the walk; the view follows the hip.

    Args:
        path: GIF file to write.
        times: Simulation time of each frame (F,) [s].
        frames: Point role -> world (x, z) at each frame (F, 2) [m].
        links: Lines to draw (:func:`stick_links`).
        steps: Step index of each frame (F,).
        title: Title above the animation.
        fps: Frames per second of the GIF.
        dpi: Resolution [dots per inch].
    """
    height = float(max(p[:, 1].max() for p in frames.values()))
    centre = frames["hip"][:, 0] if "hip" in frames else np.mean([p[:, 0] for p in frames.values()], axis=0)
    half = 1.1 * height
    fig = new_figure(6.0, 3.6)
    ax = fig.add_subplot()
    ax.set_aspect("equal")
    ax.set_ylim(-0.12 * height, 1.15 * height)
    ax.set_xlabel("world x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(title)
    ax.axhline(0.0, color="k", lw=1.2)
    marks = np.arange(np.floor(centre.min() - half), np.ceil(centre.max() + half) + 1e-9, 0.25)
    ax.plot(marks, np.zeros_like(marks), "|", color="k", ms=8)
    ax.legend(handles=_legend_handles(links), loc="upper left", frameon=False, ncol=3, fontsize=7)
    label = ax.text(0.99, 0.97, "", transform=ax.transAxes, ha="right", va="top", fontsize=8)
    drawn: list = []

    def update(k: int) -> list:
        for artist in drawn:
            artist.remove()
        drawn[:] = _draw(ax, {r: p[k] for r, p in frames.items()}, links)
        ax.set_xlim(centre[k] - half, centre[k] + half)
        label.set_text(f"t = {times[k]:.2f} s, step {int(steps[k]) + 1}")
        return [*drawn, label]

    update(0)
    fig.draw_without_rendering()  # lay out once; the frames then only move the lines and the view
    fig.set_layout_engine("none")
    with atomic_path(path) as tmp:
        FuncAnimation(fig, update, frames=times.size, blit=False).save(tmp, writer=PillowWriter(fps=fps), dpi=dpi)
    return path
