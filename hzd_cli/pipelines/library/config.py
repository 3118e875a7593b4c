"""Options of ``hzd library``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class LibraryConfig:
    """Options of ``hzd library``."""

    library: Path = setting(help="Library written by hzd sweep.", positional=True, metavar="LIBRARY.h5")
    speed: float | None = setting(None, "Requested hip velocity [m/s]: pick or interpolate a stable gait for it.")
    subject: str | None = setting(None, "Only gaits of this subject (its file, or the file's stem).")
    outputs: str | None = setting(None, "Only gaits of this output combination (Y1..Y6).")
    robot: str | None = setting(None, "Only gaits of this robot.")
    verify: bool = setting(False, "Check an interpolated gait's dominant eigenvalue against a perturbed simulation "
                           "too (hzd stability --verify).")
    output: Path | None = setting(None, "Folder of the gait YAML, its stability artifact and the figure "
                                  "[default: out/library/<library stem>].", short="-o", metavar="DIR")
    dpi: int = setting(150, "Resolution of the figure [dots per inch].")
