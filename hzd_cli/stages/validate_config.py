"""Options of ``hzd validate``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting
from hzd_cli.model.validation.engine_settings import EngineSettings


@dataclass
class ValidateConfig:
    """Options of ``hzd validate``."""

    source: Path = setting(help="Gait (an 'optimize' or 'stability' artifact, a gait YAML) or trajectory (a "
                           "'trajectory' artifact of hzd export-trajectory; a CSV or YAML one with --gait).",
                           positional=True, metavar="GAIT_OR_TRAJECTORY")
    gait: Path | None = setting(None, "The gait of a CSV or YAML trajectory (those formats do not carry it); "
                                "overrides the one a trajectory artifact carries.", metavar="GAIT")
    engine: str = setting("mujoco", "Physics engine of the replay.", choices=("mujoco",))
    steps: int = setting(20, "Steps to walk (foot strikes after the first).")
    controller: str = setting("pd+ff", "Joint PD tracking with the exported feed-forward torques (pd+ff) or "
                              "without them (pd, Zhao (54)), or the gait's human-inspired controller (io, Ames "
                              "(17) / Zhao (32), (34): the loop hzd stability analyses) evaluated on hzd's model at "
                              "the engine's state.", choices=("pd", "pd+ff", "io"))
    kp: float = setting(1000.0, "PD proportional gain [N m/rad] (pd, pd+ff).")
    kd: float = setting(40.0, "PD derivative gain [N m s/rad] (pd, pd+ff).")
    rate: float = setting(500.0, "Samples per second of the trajectory exported from a gait [Hz].")
    slip_limit: float = setting(0.01, "A contact point sliding farther than this along the ground while it "
                                "touches it ends the run [m].")
    stride_tolerance: float = setting(0.05, "Largest relative difference of a step's duration from hzd's for a "
                                      "pass.")
    contact_timeconst: float = setting(EngineSettings.contact_timeconst, "MuJoCo contact stiffness as its solref "
                                       "time constant [s] (at least two physics steps; MuJoCo's own default is "
                                       "0.02, a hard rubber).")
    contact_dampratio: float = setting(EngineSettings.contact_dampratio, "Damping ratio of MuJoCo's contacts, its "
                                       "solref[1] (MuJoCo's own default is 1, critical damping).")
    reference: Path | None = setting(None, "hzd's steps from a 'simulate' artifact of this gait (e.g. hzd simulate "
                                     "--controller pd) instead of simulating its closed loop here.",
                                     metavar="SIMULATE.h5")
    scale_link: list[str] = setting((), "A deliberately wrong copy: LINK=FACTOR multiplies that URDF link's mass "
                                    "and inertia in the engine only (to see what the check catches); repeatable.",
                                    metavar="LINK=FACTOR")
    video: Path | None = setting(None, "Offscreen-rendered animation of the walk (.mp4 or .gif).", metavar="FILE")
    output: Path | None = setting(None, "Artifact to write [default: out/<source>.validation.h5].", short="-o",
                                  metavar="FILE")
