"""Families of gaits and the library's summary table.

A family is the items of a library that differ only in speed, seed and starts
(:data:`NOT_FAMILY`): one row of the table ``hzd library`` and ``hzd sweep`` print, one
column per speed, each cell the best entry of that family at that speed (:func:`rank`:
stable first, then lowest cost (11)). Labels name an item by the options that vary over
the library, so that a row reads as what sets it apart from the others.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from hzd_cli.pipelines.library.entry import OPTION_COLUMNS, Entry

#: Options that do not separate families of gaits (the speed is what a family varies).
NOT_FAMILY = ("speed", "seed", "starts")


def family_of(entry: Entry) -> tuple:
    """What a family of gaits shares: every option but the speed, the seed and the starts."""
    return tuple((k, entry.options.get(k)) for k in OPTION_COLUMNS if k not in NOT_FAMILY)


def families_of(entries: list[Entry]) -> dict[tuple, list[Entry]]:
    """The entries grouped by family (:func:`family_of`), families in the order they first appear."""
    families: dict[tuple, list[Entry]] = {}
    for e in entries:
        families.setdefault(family_of(e), []).append(e)
    return families


def varying_options(options: list[dict[str, Any]], exclude: tuple[str, ...] = NOT_FAMILY) -> list[str]:
    """Option names (but ``exclude``) whose values differ between option sets (the labels' parts);
    subject and outputs when none does."""
    names = [k for k in OPTION_COLUMNS if k not in exclude and len({repr(o.get(k)) for o in options}) > 1]
    return names or ["subject", "outputs"]


def options_label(options: dict[str, Any], names: list[str]) -> str:
    """Short label of an option set from the options that vary ('subject1 Y3 speed=1.05')."""
    parts = []
    for name in names:
        value = options.get(name)
        if name in ("subject", "fit", "robot") and value and Path(str(value)).suffix:
            parts.append(Path(str(value)).stem)
        elif name == "outputs":
            parts.append(str(value))
        else:
            parts.append(f"{name}={value}")
    return " ".join(parts) or "all"


def rank(e: Entry) -> tuple:
    """Sort key of entries, best first: stable before not, then lower cost (11)."""
    return (not e.stable, e.cost if math.isfinite(e.cost) else math.inf)


def best_per_speed(entries: list[Entry]) -> dict[float, Entry]:
    """Per speed (rounded to 1 mm/s), the lowest-cost stable entry, else the first one."""
    best: dict[float, Entry] = {}
    for e in entries:
        speed = round(e.speed, 3) if math.isfinite(e.speed) else math.nan
        old = best.get(speed)
        if old is None or rank(e) < rank(old):
            best[speed] = e
    return best


def summary_table(entries: list[Entry]) -> list[str]:
    """One row per family, one column per speed: 'cost |lambda|' of the best stable gait, else its status."""
    if not entries:
        return []
    names = varying_options([e.options for e in entries])
    families = families_of(entries)
    speeds = sorted({round(e.speed, 3) for e in entries if math.isfinite(e.speed)})
    labels = {f: options_label(members[0].options, names) for f, members in families.items()}
    width = max(12, *(len(v) for v in labels.values())) + 2
    lines = [f"{'family':<{width}}" + "".join(f"{f'v = {v:g}':>20}" for v in speeds),
             f"{'':<{width}}" + "".join(f"{'cost  max|lambda|':>20}" for _ in speeds)]
    for fam, members in sorted(families.items(), key=lambda kv: labels[kv[0]]):
        best = best_per_speed(members)
        lines.append(f"{labels[fam]:<{width}}" + "".join(_table_cell(best.get(v)) for v in speeds))
    return lines


def _table_cell(e: Entry | None) -> str:
    """A cell of the summary table, 20 characters wide."""
    if e is None:
        return f"{'-':>20}"
    if e.stable:
        return f"{e.cost:>9.3f}  {e.max_magnitude:>9.2e}"
    if e.status == "unstable":
        return f"{'unstable ' + format(e.max_magnitude, '.3f'):>20}"
    return f"{e.status:>20}"
