"""A robot of one's own with no start gait gets a gait from the human data (issue 17): AMBER2's
generator at 1.40 m, 40 kg and 80 N m, added as URDF + YAML, designed by collocation from the mean
subject's fit, checked by the simulator and the Poincare map, and walked within its torque bounds.

The fast variant of `python bench/bench_design_from_fit.py --robot ...`: a mesh of 4 intervals per
domain (refined by projection where the check needs it) and IPOPT's iterations capped at 110, past
the first point near every row (about iteration 90 on this problem)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.own_robot import TORQUE, write_small_amber2


@pytest.mark.slow
def test_a_robot_with_no_start_gets_a_stable_gait_within_its_torque_bounds(tmp_path):
    robot = write_small_amber2(tmp_path)
    gait = tmp_path / "small.optimize.h5"
    designed = CliRunner().invoke(hzd, ["optimize", "--robot", str(robot), "--intervals", "4", "--max-iterations",
                                        "110", "--json", "-o", str(gait)])
    assert designed.exit_code == 0, designed.output
    summary = json.loads(designed.output)
    assert summary["method"] == "collocation" and summary["subject"] == "subject_mean"
    assert summary["step_difference"] <= 5e-3 and summary["max_eigenvalue"] < 1.0
    walked = CliRunner().invoke(hzd, ["simulate", str(gait), "--steps", "3", "--json", "-o", str(tmp_path / "s.h5")])
    assert walked.exit_code == 0, walked.output
    assert json.loads(walked.output)["max_torque"] <= TORQUE * (1 + 1e-6)
