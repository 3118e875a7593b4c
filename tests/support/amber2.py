"""AMBER2's multi-domain system (Zhao Ex. 3), its human start, the HIO problem of the shipped
gait (Zhao Appendix A) and an independent integration of one domain of the closed loop."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot, urdf_text_of
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.human_inspired import HIOProblem, HIOSettings
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.robot.robot import Robot
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.zero_dynamics.surface_point import velocity_output_value
from hzd_cli.stages.optimize_multi_domain import human_start

SUBJECT = Path("data/subject1.csv")
#: The xdist group of the tests of the shipped gait's difference Jacobians (tests/model/optimization/conftest.py).
SHIPPED_JACOBIANS = "amber2-shipped-jacobians"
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


@lru_cache(maxsize=None)
def shipped_problem() -> tuple[HIOProblem, np.ndarray]:
    """The HIO problem of the mean subject (eps = 10) and beta of the shipped solution."""
    return new_shipped_problem()


def new_shipped_problem(subject: Path = MEAN) -> tuple[HIOProblem, np.ndarray]:
    """As :func:`shipped_problem`, a new instance (no evaluations cached), for ``subject``'s data."""
    data = read_subject_csv(subject)
    gait, _, _ = human_start(amber2(), data, NAMES)
    problem = HIOProblem(amber2(), HumanOutputs.of_subject(data, NAMES), gait, HIOSettings(epsilon=10.0))
    spec = load_gait(SHIPPED_GAIT)
    return problem, problem.start_from_gait(spec.gait, spec.initial_state)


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
    raw.pop("start")                  # its gait and design lie beside the shipped YAML only
    raw.pop("design")
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    desc = load_robot_description(path)
    return Robot(desc, urdf_text_of(desc, None))


def flow_to_hip(loop: ClosedLoop, i: int, x0: np.ndarray, p0: float, hip_end: float) -> np.ndarray:
    """Integrate domain i of the closed loop (DOP853, 1e-11) until y_sa reaches hip_end."""
    robot, n = loop.robot, loop.robot.nq

    def event(_t, x):
        return velocity_output_value(robot, loop.gait, x[:n]) - hip_end

    event.terminal = True
    sol = solve_ivp(lambda _t, x: loop.evaluate(i, x, p0, None).xdot, (0.0, 2.0), x0, method="DOP853",
                    rtol=1e-11, atol=1e-11, events=event)
    return sol.y_events[0][0]
