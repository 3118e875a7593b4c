"""Subject 1's kneed biped as Theorem 1 poses it: the pieces of its under-actuated problem (Ames 2011 Sect. 6), and
its full-HZD problem."""

from __future__ import annotations

from dataclasses import dataclass

from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.optimization.phzd_problem import PHZDProblem
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import HybridZeroDynamics
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.stages.fit import fit_subject
from hzd_cli.stages.optimize_theorem1 import start_gait
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


@dataclass(frozen=True)
class UnderActuated:
    """The constructions of ``hzd optimize --subject data/subject1.csv --actuation under`` (Y1) and its start."""

    constraints: PHZDConstraints
    zero_dynamics: HybridZeroDynamics
    data: HumanOutputs
    template: Gait


def subject1_under_actuated() -> UnderActuated:
    """New instances (no caches shared with other tests); the start is the unconstrained CWF fit."""
    names = COMBINATIONS["Y1"]
    subject = read_subject_csv(SUBJECT)
    system = HybridSystem(RobotChoice.resolve("kneed_biped", SUBJECT).build(), "under")
    constraints = PHZDConstraints(system)
    return UnderActuated(constraints, HybridZeroDynamics(system, constraints), HumanOutputs.of_subject(subject, names),
                         start_gait(names, fit_subject(subject, names, "cwf")))


def subject1_full_hzd() -> PHZDProblem:
    """``hzd optimize --subject data/subject1.csv --hzd full`` (Y1, fully actuated) as a new problem:
    Theorem 1 with (C2') from the unconstrained CWF fit (its ``template``)."""
    names = COMBINATIONS["Y1"]
    subject = read_subject_csv(SUBJECT)
    system = HybridSystem(RobotChoice.resolve("kneed_biped", SUBJECT).build(), "full")
    return PHZDProblem(PHZDConstraints(system), HumanOutputs.of_subject(subject, names),
                       start_gait(names, fit_subject(subject, names, "cwf")), full_hzd=True)
