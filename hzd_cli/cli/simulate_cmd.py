"""``hzd simulate``: the closed-loop hybrid system over several steps."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.simulate_config import SimulateConfig


@stage_command(hzd, "simulate", SimulateConfig, "simulate", help="""Simulate the closed-loop hybrid system of a gait.

Event-driven simulation (Ames (19)): each domain is integrated to its guard, the
impact map (Ames (4)) and the relabelling (Ames (8)) are applied, and the next
step begins. Starts from the gait's fixed point (or, for a hand-written gait YAML,
from the PHZD point of Ames (23)-(26)), optionally perturbed. Reports max |y2|, the
convergence of y1, joint speeds, torques and admissibility, and stops with a clear
message where the robot falls.""")
def simulate(config: SimulateConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.simulate import run_simulate

    return run_simulate(config)
