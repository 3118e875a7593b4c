"""Options of ``hzd optimize``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting


@dataclass
class OptimizeConfig:
    """Options of ``hzd optimize``."""

    subject: Path | None = setting(None, "Subject file with the human data (and, for the kneed biped, the "
                                   "anthropometrics); not used by a robot whose reference is a SLIP gait "
                                   "(ATRIAS).", metavar="SUBJECT.csv")
    robot: str = setting("kneed_biped", "Robot: a shipped name, a robot YAML or a URDF with its YAML.")
    params: str | None = setting(None, "Published kneed-biped parameters instead of the subject's "
                                 "(ames_s1..3, jiang_s1..9, jiang_mean).")
    placement: str = setting("ames", "Kneed-biped mass placement: point masses at the segment midpoints (Ames) "
                             "or Winter's centres of mass and radii of gyration.", choices=("ames", "winter"))
    outputs: str | None = setting(None, "Output combination Y1..Y6 (Jiang Table III; Y1 is Ames 2011's) or names "
                                  "(velocity-modulating first) [default: the robot YAML's optimize.outputs, else "
                                  "Y1].")
    actuation: str = setting("full", "Domain cycle: 'full' (actuated ankle) or 'under' (no ankle torque, "
                             "Ames Sect. 6); a robot with a single cycle (AMBER2, ATRIAS: 'multi_domain') uses it.")
    method: str | None = setting(None, "Gait problem: theorem1 (Ames Theorem 1, single domain), slip (Zhao (63)) or "
                                 "collocation (any cycle, direct collocation by IPOPT) [default: the robot YAML's "
                                 "optimize.method (collocation for Bolt), else theorem1 for a single domain, slip "
                                 "for a SLIP reference, collocation for any other multi-domain cycle].",
                                 choices=("theorem1", "slip", "collocation"))
    hzd: str = setting("partial", "Constraint (C2) for partial HZD or (C2') for full HZD (Ames Theorem 1 and "
                       "its remark).", choices=("partial", "full"))
    fit: Path | None = setting(None, "A 'fit' artifact to start from (default: fit the subject on the fly).",
                               metavar="FIT.h5")
    max_step_time: float | None = setting(None, "Upper bound on tau(vartheta), the step time on the zero dynamics "
                                          "[s] (default: the human step's duration t^H[K], as in Ames Sect. 5).")
    speed: float | None = setting(None, "Required hip velocity v_hip [m/s] (a constraint; default: free).")
    step_length: float | None = setting(None, "Required step length at impact, swing foot ahead of the stance foot "
                                        "[m] (a constraint; default: free).")
    starts: int = setting(3, "Starts of the multi-start search (the fit, then seeded perturbations of it).")
    seed: int = setting(0, "Seed of the perturbed starts (same seed, same result).")
    epsilon: float = setting(20.0, "Controller gain eps [1/s] stored with the gait for simulate and stability.")
    velocity_output: str = setting("p_hip_lin", "Multi-domain cycles: the velocity-modulating output (Zhao (41)).")
    sigma: float = setting(0.1, "Multi-domain: bound on the output-rate jump of a minor impact, Zhao (RC6) [rad/s].")
    h_max: float = setting(0.01, "Multi-domain: peak of the swing-foot clearance quadratic, Zhao (RC9-10) [m].")
    min_step_length: float = setting(0.2, "Multi-domain: MIN_steplength of Zhao (RC11), stance toe to swing heel "
                                     "at the strike [m].")
    max_iterations: int | None = setting(None, "Collocation's IPOPT iteration limit (at least 1) [default: "
                                         "500]; slip's evaluation limit of the cost phase (the cost (59) "
                                         "on the constraints; a Jacobian counts one; 0 skips it and returns the "
                                         "restored gait) [default: 0, its Jacobians take ~30 s].")
    restore_evaluations: int = setting(800, "Slip: evaluation limit of each restoration of the constraints "
                                       "(before and after the cost phase).")
    workers: int = setting(2, "Multi-domain: processes for slip's difference Jacobians; collocation with 2 or "
                           "more designs the robot's reference subject beside the subject's own fit, in case it fails.")
    start: Path | None = setting(None, "Multi-domain: a gait of the same cycle to start from (an optimize artifact "
                                 "or gait YAML, e.g. a previous solution) [default: slip starts from the robot's "
                                 "shipped gait (robot YAML 'start:'), collocation from the robot YAML's design: "
                                 "or the human fit].",
                                 metavar="GAIT")
    from_scratch: bool = setting(False, "Multi-domain: ignore the robot's shipped start (robot YAML 'start:' or "
                                 "'design:') and begin from the human fit or the kinematic SLIP-like start.")
    intervals: str | None = setting(None, "Collocation: Hermite-Simpson intervals, one count for every domain or one "
                                    "per domain (e.g. 6,10,8) [default: the robot YAML's optimize.intervals, else 8 per "
                                    "domain].")
    strike_speed: float | None = setting(None, "Collocation: largest downward speed of the striking point just before "
                                         "each impact [m/s] (a gentler strike) [default: the robot YAML's "
                                         "optimize.strike_speed, else no bound].")
    max_eigenvalue: float | None = setting(None, "Collocation, one domain with a point foot and one unactuated "
                                           "degree of freedom (Bolt, the under-actuated kneed biped): largest "
                                           "eigenvalue delta^2 of the restricted Poincare map, in (0, 1) (a more "
                                           "stable gait) [default: no bound].")
    output: Path | None = setting(None, "Artifact to write [default: out/<subject>.<outputs>.optimize.h5].",
                                  short="-o", metavar="FILE")
