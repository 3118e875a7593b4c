"""A robot of one's own with no start gait gets a gait from the human data (issue 17): AMBER2's
generator at 1.40 m, 40 kg and 80 N m, added as URDF + YAML.

In `make test`: its problem from the mean subject's fit is posed by collocation with exact
derivatives. In `make test-long` (about a minute): it is designed from the fit, checked by the
simulator and the Poincare map, and walked within its torque bounds. That is a mesh of 4 intervals per
domain (refined by projection where the check needs it) and IPOPT's iterations capped at 110, past
the first point near every row (about iteration 90 on this problem)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.own_robot import TORQUE, write_small_amber2
from tests.support.paths import REPO


def test_a_robot_with_no_start_is_posed_by_collocation_with_exact_derivatives(tmp_path):
    from pathlib import Path

    from hzd_cli.io.robot_library import RobotChoice
    from hzd_cli.model.dynamics.hybrid_system import HybridSystem
    from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
    from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
    from hzd_cli.model.optimization.derivative_check import check_derivatives
    from hzd_cli.stages.optimize import OptimizeConfig
    from hzd_cli.stages.optimize_methods import method_for
    from hzd_cli.stages.optimize_collocation import reference_of

    robot = write_small_amber2(tmp_path)
    config = OptimizeConfig(robot=str(robot), subject=Path(str(REPO / "data" / "subject_mean.csv")))
    system = HybridSystem(RobotChoice.resolve(str(robot)).build(), "multi_domain")
    assert method_for(config.method, system).name == "collocation"
    assert max(a.limit for a in system.robot.description.actuators.values()) == TORQUE
    reference = reference_of(config, system)
    settings = TranscriptionSettings(epsilon=20.0, intervals=(2, 2, 2))
    template = reference.template(system)
    tr = GaitTranscription(system, template, settings, reference.cost,
                           reference.scratch(system, template, settings.fractions_of(system)))
    x = tr.x0 + 1e-3 * np.random.default_rng(0).standard_normal(tr.n)
    assert check_derivatives(tr, x, gradient=False).error < 1e-5


@pytest.mark.long
def test_a_robot_with_no_start_gets_a_stable_gait_within_its_torque_bounds(tmp_path):
    robot = write_small_amber2(tmp_path)
    gait = tmp_path / "small.optimize.h5"
    designed = CliRunner().invoke(hzd, ["optimize", "--robot", str(robot), "--json", "-o", str(gait)])
    assert designed.exit_code == 0, designed.output
    summary = json.loads(designed.output)
    assert summary["method"] == "collocation" and summary["subject"] == "subject_mean"
    assert summary["step_difference"] <= 5e-3 and summary["max_eigenvalue"] < 1.0
    walked = CliRunner().invoke(hzd, ["simulate", str(gait), "--steps", "3", "--json", "-o", str(tmp_path / "s.h5")])
    assert walked.exit_code == 0, walked.output
    assert json.loads(walked.output)["max_torque"] <= TORQUE * (1 + 1e-6)
