"""Eigenvalues of the Poincare map: the complex plane with the unit circle and their
magnitudes (Ames Fig. 7 (a)); a gait is stable iff every magnitude is below 1."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.stages.figures.style import FIRST, LAST, new_figure, paper_style, save


@paper_style
def plot_eigenvalues(path: Path, eigenvalues: np.ndarray, *, title: str, dpi: int = 150) -> Path:
    """Write the eigenvalue figure.

    Args:
        path: PNG file to write.
        eigenvalues: Eigenvalues of the Poincare Jacobian (k,), complex.
        title: Figure title.
        dpi: Resolution [dots per inch].
    """
    lam = np.asarray(eigenvalues, dtype=complex)
    mags = np.abs(lam)
    small = 0 < mags.max() < 0.2
    fig = new_figure(12.0 if small else 9.0, 4.0)
    axes = fig.subplots(1, 3 if small else 2, width_ratios=[1.0, 1.0, 1.3] if small else [1.0, 1.3])
    _complex_plane(axes[0], lam, reach=max(1.15, 1.1 * float(mags.max())), circle=True,
                   title="Poincare map eigenvalues")
    if small:  # all far inside the circle: a second view near the origin
        r = 1.3 * float(mags.max())
        _complex_plane(axes[1], lam, reach=r, circle=False, title=rf"near the origin ($|\lambda| < {r:.2g}$)")
    _magnitudes(axes[-1], mags)
    fig.suptitle(title)
    return save(fig, path, dpi)


def _complex_plane(ax, lam: np.ndarray, *, reach: float, circle: bool, title: str) -> None:
    if circle:
        theta = np.linspace(0.0, 2.0 * np.pi, 361)
        ax.plot(np.cos(theta), np.sin(theta), color="k", lw=1.0, label="unit circle")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.axvline(0.0, color="0.6", lw=0.6)
    inside = np.abs(lam) < 1
    ax.plot(lam.real[inside], lam.imag[inside], "x", color=FIRST, ms=8, mew=1.8, label=r"eigenvalues $\lambda_i$")
    if not inside.all():
        ax.plot(lam.real[~inside], lam.imag[~inside], "x", color=LAST, ms=8, mew=1.8, label=r"$|\lambda_i| \geq 1$")
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal")
    ax.ticklabel_format(style="sci", scilimits=(-2, 3))
    ax.set_xlabel(r"Re $\lambda$")
    ax.set_ylabel(r"Im $\lambda$")
    ax.set_title(title)
    if circle:
        ax.legend(loc="lower left", frameon=False, fontsize=7.5)


def _magnitudes(ax, mags: np.ndarray) -> None:
    order = np.argsort(-mags)
    ax.bar(np.arange(1, mags.size + 1), mags[order], width=0.6, color=[FIRST if m < 1 else LAST for m in mags[order]])
    ax.axhline(1.0, color="k", ls="--", lw=1.0, zorder=3)
    positive = mags[mags > 0]
    if positive.size and (positive.max() < 0.05 or positive.max() / positive.min() > 100):
        ax.set_yscale("log")  # magnitudes spread over decades: a linear axis shows only the largest
        ax.set_ylim(max(positive.min() / 5, 1e-16), 30.0 * max(1.0, positive.max()))
    else:
        ax.set_ylim(0.0, 1.25 * max(1.0, mags.max()))
    ax.annotate(r"stability limit $|\lambda| = 1$", (0.02, 1.0), xycoords=("axes fraction", "data"),
                xytext=(0, 3), textcoords="offset points", fontsize=8, zorder=3,
                bbox={"facecolor": "white", "edgecolor": "none", "pad": 1.0})
    ax.set_xticks(np.arange(1, mags.size + 1))
    ax.set_xlabel("eigenvalue (largest magnitude first)")
    ax.set_ylabel(r"magnitude $|\lambda_i|$")
    ax.set_title(f"magnitudes (largest {mags.max():.4g})")
