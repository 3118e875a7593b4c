"""Options of ``hzd simulate``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class SimulateConfig:
    """Options of ``hzd simulate``."""

    gait: Path = setting(help="Gait: an 'optimize' artifact or a gait YAML file.", positional=True,
                         metavar="GAIT")
    steps: int = setting(10, "Number of steps to simulate.")
    epsilon: float | None = setting(None, "Controller gain eps [1/s] (default: the gait's).")
    perturb: list[str] = setting((), "Perturb the initial state: COORDINATE=DELTA for a position [rad or m], "
                                 "COORDINATE_dot=DELTA for a velocity; repeatable. The state is projected back "
                                 "onto the guard with the stance contacts and the loop closures held.",
                                 metavar="NAME=DELTA")
    rtol: float = setting(1e-10, "Relative tolerance of the integrator.")
    atol: float = setting(1e-10, "Absolute tolerance of the integrator.")
    friction: bool = setting(False, "Stop where a contact leaves its friction cone (default: only report the "
                             "largest |F_x|/F_z).")
    controller: str = setting("io", "Controller: the human-inspired input/output linearization (Ames (17)) or "
                              "joint PD tracking of an exported trajectory (Zhao (54)).", choices=("io", "pd"))
    trajectory: Path | None = setting(None, "Trajectory to track with --controller pd (from hzd export-trajectory: "
                                      ".h5, .csv or .yaml).", metavar="TRAJ")
    kp: float = setting(1000.0, "PD proportional gain [N m/rad].")
    kd: float = setting(40.0, "PD derivative gain [N m s/rad] (larger gains make the integration stiff and slow).")
    feedforward: bool = setting(True, "Add the trajectory's feed-forward torques to the PD law.")
    unilateral: bool = setting(True, "Stop where the stance contact pulls on the ground; --no-unilateral pins it, "
                               "as the model of Ames 2011 (1), and reports where it would pull.")
    output: Path | None = setting(None, "Artifact to write [default: out/<gait>.simulate.h5].", short="-o",
                                  metavar="FILE")
