"""The optimize stage's targets (a speed and a step length are met) and its check of the solution by simulation."""

from dataclasses import replace

import numpy as np
import pytest

from hzd_cli.errors import InfeasibleError
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.optimize_theorem1 import simulated_check
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def test_speed_and_step_length_targets_are_met(tmp_path):
    fast = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, speed=1.2, output=tmp_path / "v.h5"))
    assert fast.spec.gait.v_hip == pytest.approx(1.2, abs=1e-9)
    long = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, step_length=0.6, output=tmp_path / "L.h5"))
    assert long.step_length == pytest.approx(0.6, abs=1e-8)


def test_the_solution_is_simulated_before_it_is_written(optimized):
    """Theorem 1's rows do not hold the stance force along the step, so the solution is simulated from its
    x^- with every check: subject 1's gait returns to x^- to 1e-8; the same x^- with v_hip 2 % higher (off
    its surface) ends 0.37 away and with v_hip 30 % higher its impact pulls on the ground, each refused."""
    result, _ = optimized
    assert result.simulated_difference < 1e-8
    assert result.simulated_step_time == pytest.approx(0.5520, abs=1e-3)    # hzd simulate's; tau(vartheta) 0.5436
    spec = result.spec
    for factor, words in ((1.02, "does not return to the optimized x"), (1.3, "pulls on the ground")):
        gait = spec.gait.with_vector(np.concatenate([[spec.gait.v_hip * factor], spec.gait.vector()[1:]]))
        with pytest.raises(InfeasibleError, match=words):
            simulated_check(replace(spec, gait=gait), "single_support")


def test_subject_11s_swing_foot_is_kept_off_the_ground_between_the_clearance_checks(tmp_path):
    """With clearance checked 5 % of the step apart, subject 11's swing foot touched the ground between two
    checks, so the simulated step ended at 0.504 s instead of 0.655 s with a pulling impact; 1 % apart the
    solution (cost 2.0960 against 2.0952) walks: its simulated step returns to x^-."""
    result = run_optimize(OptimizeConfig(subject=REPO / "data" / "subject11.csv", starts=1, output=tmp_path / "s.h5"))
    assert result.result.success and result.simulated_difference < 1e-6
    assert result.result.cost == pytest.approx(2.0960, abs=1e-3)
