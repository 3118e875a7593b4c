"""A robot of one's own with no start gait: AMBER2's generator at 1.40 m and 40 kg with 80 N m
torque bounds (issue 17), written as URDF + robot YAML the way a user adds a robot."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

from hzd_cli.io.robot_library import ROBOTS_DIR
from tests.support.paths import REPO

HEIGHT, MASS, TORQUE = 1.40, 40.0, 80.0


def write_small_amber2(folder: Path) -> Path:
    """small_amber2.urdf and small_amber2.yaml in folder (AMBER2's YAML without its start gait, its
    reference subject the mean subject); returns the YAML's path."""
    spec = importlib.util.spec_from_file_location("amber2_make_urdf", ROBOTS_DIR / "amber2" / "make_urdf.py")
    generator = sys.modules.setdefault(spec.name, importlib.util.module_from_spec(spec))
    spec.loader.exec_module(generator)
    (folder / "small_amber2.urdf").write_text(generator.amber2_urdf(HEIGHT, MASS))
    text = (ROBOTS_DIR / "amber2" / "robot.yaml").read_text()
    text = text.replace("name: amber2", "name: small_amber2").replace("{file: amber2.urdf}", "{file: small_amber2.urdf}")
    text = re.sub(r"^(start|design): .*\n", "", text, flags=re.M)
    text = re.sub(r"^subject: .*\n", f"subject: {REPO / 'data' / 'subject_mean.csv'}\n", text, flags=re.M)
    text = text.replace("limit: 150.0", f"limit: {TORQUE}")
    path = folder / "small_amber2.yaml"
    path.write_text(text)
    return path
