"""AMBER2's multi-domain system (Zhao Ex. 3) and its human start (the ECWF fit as a gait)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot, urdf_text_of
from hzd_cli.human.subject import Subject
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_kinematics import HumanKinematics
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.robot.robot import Robot
from hzd_cli.stages.fit import fit_subject

SUBJECT = Path("data/subject1.csv")
#: The xdist group of the tests that read the one `hzd run` of configs/zhao2016_amber2.yaml
#: (tests/integration/conftest.py).
AMBER2_RUN = "zhao2016-amber2-run"
#: Steps that run simulates (configs/zhao2016_amber2.yaml: 10; the run's other changes are in its fixture).
AMBER2_RUN_STEPS = 3


@lru_cache(maxsize=None)
def amber2() -> HybridSystem:
    return HybridSystem(load_robot("amber2"), "multi_domain")


SHIPPED_GAIT = ROBOTS_DIR / "amber2" / "gait_subject_mean.yaml"
MEAN = Path("data/subject_mean.csv")
#: AMBER2's outputs (Zhao Ex. 9), the velocity output first.
NAMES = ("p_hip_lin", "theta_sa", "theta_sk", "theta_tor", "theta_nsf", "theta_nsk", "theta_hip")


def human_start(system: HybridSystem, subject: Subject,
                names: tuple[str, ...]) -> tuple[Gait, float, tuple[float, float]]:
    """The ECWF fit (26) of the outputs as a gait, the human hip offset p0 [m] and the shares of the
    step at heel lift and at foot flat (the ends of v^i and v+)."""
    fit = fit_subject(subject, names, "ecwf")
    params = fit.params()
    gait = Gait(names[0], float(params[names[0]][0]), names[1:], {n: "ecwf" for n in names[1:]},
                {n: params[n] for n in names[1:]})
    p0 = float(np.asarray(output(names[0])(HumanKinematics.of_subject(subject)))[0])
    events = (subject.metadata or {}).get("events", {})
    shares = (float(events.get("stance_heel_lift", {}).get("mean_fraction", 0.5)),
              float(events.get("stance_foot_flat", {}).get("mean_fraction", 0.15)))
    return system.gait_for(gait), p0, shares


@lru_cache(maxsize=None)
def start():
    subject = read_subject_csv(SUBJECT)
    gait, p0, shares = human_start(amber2(), subject, NAMES)
    return subject, gait, p0, shares, HumanOutputs.of_subject(subject, NAMES)


def declared_robot(tmp_path: Path, outputs: dict) -> Robot:
    """AMBER2 with the robot-declared ``outputs`` in a copy of its YAML."""
    raw = yaml.safe_load((ROBOTS_DIR / "amber2" / "robot.yaml").read_text())
    raw["outputs"] = outputs
    raw["urdf"] = {"file": str(ROBOTS_DIR / "amber2" / "amber2.urdf")}
    raw.pop("design")                 # its design lies beside the shipped YAML only
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    desc = load_robot_description(path)
    return Robot(desc, urdf_text_of(desc, None))
