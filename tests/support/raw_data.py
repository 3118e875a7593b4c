"""The raw motion-capture files under data/raw, the trial options of the tests, ``hzd prepare-data``
as a user calls it, and a writer of Fukuchi-format marker files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.human.trial_analysis import TrialOptions
from tests.support.paths import REPO

RAW = REPO / "data" / "raw"
WBDS01 = RAW / "fukuchi2018" / "WBDS01walkO01Cmkr.txt"
WBDS01_GRF = RAW / "fukuchi2018" / "WBDS01walkO01Cgrf.txt"
STATIC = RAW / "fukuchi2018" / "WBDS01static1.txt"
WALK1, WALK1_FORCES = RAW / "bmclab" / "walk1.trc", RAW / "bmclab" / "walk1.forces"
WALK2, WALK2_FORCES = RAW / "bmclab" / "walk2.trc", RAW / "bmclab" / "walk2.forces"
OPTIONS = TrialOptions(cutoff_hz=6.0, samples=101, heel_strike="markers", force_threshold=20.0,
                       toe_clearance=0.015, foot_rate_threshold=0.5)


def run(*args: object):
    """Invoke ``hzd prepare-data ARGS`` in-process; returns click's Result."""
    return CliRunner().invoke(hzd, ["prepare-data"] + [str(a) for a in args])


def write_fukuchi(path: Path, t: np.ndarray, markers: dict[str, np.ndarray]) -> Path:
    """Write markers [m] as a Fukuchi-style .txt file in [mm]."""
    names = list(markers)
    header = "\t".join(["Time"] + [f"{n}{a}" for n in names for a in "XYZ"])
    data = np.column_stack([t] + [markers[n] * 1000 for n in names])
    np.savetxt(path, data, delimiter="\t", header=header, comments="", fmt="%.6f")
    return path
