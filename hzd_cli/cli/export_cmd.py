"""``hzd export-trajectory``: joint trajectories of a gait for a robot's joint controller."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.export_config import ExportConfig


@stage_command(hzd, "export-trajectory", ExportConfig, "export-trajectory", help="""Export the desired joint trajectories of a gait.

The PHZD reconstruction of Zhao et al. Sect. VI: desired joint positions and velocities
from the outputs on the zero dynamics surface (43), with the closed-form hip evolution
(53) in fully actuated domains (the zero dynamics integrated in under-actuated ones),
plus the feed-forward torques of the nominal gait, keyed by the URDF's joint names with
the phase variable tau. Formats: HDF5 (artifact), CSV, YAML (docs/formats.md).""")
def export_trajectory(config: ExportConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.export import run_export

    return run_export(config)
