"""Options of ``hzd stability``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting

#: Default central-difference step of the Jacobian [rad, rad/s]: hzd_cli.model.stability.poincare's
#: DEFAULT_STEP (justified there; a test checks that the two agree).
DEFAULT_STEP = 1e-4


@dataclass
class StabilityConfig:
    """Options of ``hzd stability``."""

    gait: Path = setting(help="Gait: an 'optimize' artifact or a gait YAML file.", positional=True,
                         metavar="GAIT")
    epsilon: float | None = setting(None, "Controller gain eps [1/s] (default: the gait's).")
    step: float = setting(DEFAULT_STEP, "Central-difference step of the Jacobian [rad, rad/s]; with the "
                          "default tolerances 1e-4 keeps truncation and integration noise near 1e-7.")
    rtol: float = setting(1e-10, "Relative tolerance of the integrator.")
    atol: float = setting(1e-10, "Absolute tolerance of the integrator.")
    verify: bool = setting(True, "Check the dominant eigenvalue against the contraction of a perturbed "
                           "simulation.")
    verify_steps: int = setting(6, "Steps of that perturbed simulation.")
    output: Path | None = setting(None, "Artifact to write [default: out/<gait>.stability.h5].", short="-o",
                                  metavar="FILE")
