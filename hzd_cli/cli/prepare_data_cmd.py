"""``hzd prepare-data``: raw motion capture -> subject file (thin command)."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.prepare_data_config import PrepareDataConfig

HELP = """Turn marker trials of one subject into a subject file (one averaged step).

Reads RAW marker trials (Fukuchi .txt, .trc or .c3d; several are pooled) through a
marker map (--markers: a preset or a YAML file), or OpenSim IK angles (--angles),
low-pass filters the body points, projects them to the sagittal plane of the walking
direction found in the data, detects heel strikes of both legs, cuts steps from a heel
strike to the next heel strike of the other leg, time-normalises and averages them
(with SD), and writes the subject CSV plus an HDF5 artifact with every step. Method:
docs/prepare_data.md; file formats and marker maps: docs/formats.md.

Example: hzd prepare-data data/raw/fukuchi2018/WBDS01walkO01Cmkr.txt
--forces data/raw/fukuchi2018/WBDS01walkO01Cgrf.txt -o data/subject1.csv

Clusters plus a static trial: hzd prepare-data data/raw/opensim/subject01_walk1.trc
--markers opensim-gait --static data/raw/opensim/subject01_static.trc
--forces data/raw/opensim/subject01_walk1_grf.mot -o out/opensim.csv
"""


@stage_command(hzd, "prepare-data", PrepareDataConfig, "prepare-data", help=HELP)
def prepare_data(config: PrepareDataConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.prepare_data import run_prepare_data

    return run_prepare_data(config)
