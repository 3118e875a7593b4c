"""``hzd validate``: replay an exported gait in an independent physics engine (MuJoCo)."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.validate_config import ValidateConfig


@stage_command(hzd, "validate", ValidateConfig, "validate", help="""Replay a gait in MuJoCo and compare it with hzd's own simulation.

Builds a MuJoCo copy of the robot from its URDF and robot YAML (planar base, ground,
contact spheres with the YAML's friction, loop closures as equality constraints, springs
as tendons, torque limits on the actuators), plays the gait's exported step with joint PD
tracking (and feed-forward torques), state-based through tau as 'hzd simulate
--controller pd' does (Zhao (54)-(55)), or with --controller io applies the gait's
human-inspired controller computed on hzd's model at the engine's state, and reports steps walked (a fall or a slip ends
the run), step time and length per step beside hzd's, tracking error rms, largest torque,
slip, penetration and impact duration. Writes a 'validation' artifact; --video renders
the walk offscreen (EGL or OSMesa).""")
def validate(config: ValidateConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.validate import run_validate

    return run_validate(config)
