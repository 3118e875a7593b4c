"""``hzd stability``: Poincare map eigenvalues of a gait."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.stability_config import StabilityConfig


@stage_command(hzd, "stability", StabilityConfig, "stability", help="""Poincare-map stability of a gait.

Finds the fixed point of the return map on the guard by Newton's method from the
gait's point, computes the Jacobian of the map by central differences in local
coordinates of the stance-contact manifold, and prints its eigenvalue magnitudes
(Ames Sect. 2 and 6: stable iff all are below 1), the distance between the given
point and the numerical fixed point, and a check of the dominant eigenvalue against
a perturbed simulation.""")
def stability(config: StabilityConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.stability import run_stability

    return run_stability(config)
