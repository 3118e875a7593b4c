"""``hzd optimize``: the gait closest to a reference with (partial) hybrid zero dynamics."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.optimize_config import OptimizeConfig


@stage_command(hzd, "optimize", OptimizeConfig, "optimize-phzd", help="""Find the gait closest to the human data with partial hybrid zero dynamics.

Minimizes the human-data cost (Ames (11)) over the walking-function parameters
subject to the PHZD constraints (C1)-(C3) of Ames Theorem 1, computed in closed
form from the robot (inverse kinematics on the guard (23), zero-dynamics velocity
(26), impact map (4)); with --actuation under the zero dynamics are integrated to
make the fixed point periodic. Prints a table like Ames Table 2 / Jiang Table III
and writes an 'optimize' artifact with the parameters and the fixed point.

--method picks the gait problem: theorem1 (the above, the default on a single
domain), slip (Zhao's (63), ATRIAS's default) or collocation (any cycle as one
sparse NLP by IPOPT from the human fit, the default of every other multi-domain
cycle and of Bolt; the design is written only if the simulator walks it as
designed and it is stable).""")
def optimize(config: OptimizeConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.optimize import run_optimize

    return run_optimize(config)
