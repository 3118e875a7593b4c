"""Where the files shipped with hzd lie: robots, subject data and paper configurations."""

from __future__ import annotations

import sysconfig
from pathlib import Path

from hzd_cli.errors import RobotModelError

#: The project folder (the package is installed in editable mode beside robots/, data/, configs/).
PROJECT_DIR = Path(__file__).resolve().parents[2]
ROBOTS_DIR = PROJECT_DIR / "robots"
DATA_DIR = PROJECT_DIR / "data"
CONFIGS_DIR = PROJECT_DIR / "configs"


def example_robot_data_dir() -> Path:
    """Folder of the URDFs of the example-robot-data wheel (no Python module in version 6)."""
    for key in ("purelib", "platlib", "data"):
        candidate = Path(sysconfig.get_paths()[key]) / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
        if candidate.is_dir():
            return candidate
    raise RobotModelError("the example-robot-data package is not installed", file="example-robot-data",
                          hint="pip install example-robot-data")
