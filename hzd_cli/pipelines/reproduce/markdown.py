"""Small Markdown helpers for the reproduction reports."""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from pathlib import Path


def table(headers: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """A GitHub-flavoured Markdown table; floats with 4 significant decimals."""
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for row in rows:
        lines.append("| " + " | ".join(cell(v) for v in row) + " |")
    return "\n".join(lines)


def cell(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        if value != value:  # NaN
            return "-"
        return f"{value:.3e}" if (abs(value) < 1e-3 and value != 0.0) or abs(value) >= 1e4 else f"{value:.4f}"
    return str(value)


def span(values: Iterable[float]) -> str:
    """'min - max' of finite values."""
    finite = [v for v in values if v == v]
    return f"{min(finite):.4f} - {max(finite):.4f}" if finite else "-"


def figure_list(files: Iterable[Path], base: Path) -> str:
    """Markdown images of PNG files (paths relative to the report's folder) and links to the others."""
    lines = []
    for f in files:
        rel = os.path.relpath(f, base)
        title = Path(f).stem.replace("_", " ")
        lines.append(f"![{title}]({rel})" if str(f).endswith(".png") else f"[{title}]({rel})")
    return "\n\n".join(lines)
