"""The optimize stage's targets: a speed and a step length are met."""

import pytest

from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def test_speed_and_step_length_targets_are_met(tmp_path):
    fast = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, speed=1.2, output=tmp_path / "v.h5"))
    assert fast.spec.gait.v_hip == pytest.approx(1.2, abs=1e-9)
    long = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, step_length=0.6, output=tmp_path / "L.h5"))
    assert long.step_length == pytest.approx(0.6, abs=1e-8)
