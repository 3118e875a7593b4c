"""``hzd library LIBRARY.h5 [--speed V]``: a library's summary, its figure and a gait for a speed.

Prints the summary table (one row per family of gaits, i.e. the items that differ only in
speed, seed and starts; one column per speed), draws cost and max |eigenvalue| against
speed, and with ``--speed`` picks a gait (:mod:`~hzd_cli.pipelines.library.selection`):
the stable gait at that speed, else the parameters interpolated linearly between the two
stable neighbours of one family that bracket it (checked by ``hzd stability`` on the
result), else the nearest stable gait. The filters (subject, outputs, robot) narrow both
the table and the choice.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError
from hzd_cli.pipelines.library.config import LibraryConfig
from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.families import varying_options
from hzd_cli.pipelines.library.library_file import Library
from hzd_cli.pipelines.library.selection import Selection, select
from hzd_cli.pipelines.library.speed_figure import speed_figure


@dataclass
class LibraryResult:
    """Result of ``hzd library``: the table, the figure and the gait picked."""

    library: Library
    entries: list[Entry]
    figure: Path
    selection: Selection | None = None

    def summary(self) -> dict[str, Any]:
        return {"stage": "library", **Library(self.library.path, self.entries).summary(), "figure": str(self.figure),
                "selection": self.selection.summary() if self.selection else None}

    def report(self) -> str:
        lines = [Library(self.library.path, self.entries).report(), f"figure: {self.figure}"]
        if self.selection:
            names = varying_options([e.options for e in self.library.entries])
            lines.append(self.selection.report(list(dict.fromkeys(["subject", "outputs", *names]))))
        return "\n".join(lines)


def run_library(config: LibraryConfig) -> LibraryResult:
    """The ``hzd library`` command: table, figure and, for a speed, the gait picked and checked."""
    library = Library.read(config.library)
    entries = _filtered(library.entries, config)
    out = config.output or Path("out") / "library" / Path(config.library).stem
    selection = None
    if config.speed is not None:
        selection = select(library, entries, config.speed, out, verify=config.verify)
    figure = speed_figure(entries, out / "library.png", config.dpi, selection)
    return LibraryResult(library, entries, figure, selection)


def _filtered(entries: list[Entry], config: LibraryConfig) -> list[Entry]:
    keep = [e for e in entries
            if (config.subject is None or config.subject in (e.options["subject"],
                                                               Path(str(e.options["subject"])).stem))
            and (config.outputs is None or e.options["outputs"].upper() == config.outputs.upper())
            and (config.robot is None or e.options["robot"] == config.robot)]
    if not keep:
        raise ConfigError(f"no item of the library matches (of {len(entries)})", key="--subject/--outputs/--robot",
                          hint="hzd library LIBRARY.h5 without filters lists the families")
    return keep

