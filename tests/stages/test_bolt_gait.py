"""Bolt's shipped gait (``hzd optimize --robot bolt --subject data/subject1.csv``, direct
collocation with the torso output): a real gait of the robot in hzd's model and in MuJoCo."""

import json

import numpy as np
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.paths import REPO

GAIT = REPO / "robots" / "bolt" / "gait_subject1.yaml"


def _json(*args) -> dict:
    result = CliRunner().invoke(hzd, [*map(str, args), "--json"], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return json.loads(result.output)


def test_the_shipped_gait_walks_within_bolts_torque_bounds_and_ground_forces(tmp_path):
    """Three steps with unilateral contacts: the 2.7 N m actuators are enough, the point foot
    pushes on the ground inside its friction cone, and the step repeats (a periodic orbit)."""
    s = _json("simulate", GAIT, "--steps", "3", "-o", tmp_path / "sim.h5")
    assert s["contact_violations"] == 0 and s["min_normal_force"] > 0.0 and s["max_friction_ratio"] < 0.8
    assert max(s["torque_limit_ratio"].values()) < 1.0
    assert np.ptp(s["step_times"]) < 1e-3 and s["final_state_change"] < 1e-3


def test_the_shipped_gait_takes_two_steps_in_mujoco(tmp_path):
    """MuJoCo under the gait's own controller: two steps without a fall or a slip, the first at
    hzd's step time (docs/validation.md has the 20-step run and why later steps drift)."""
    v = _json("validate", GAIT, "--controller", "io", "--steps", "2", "-o", tmp_path / "val.h5")
    assert v["walked"] == 2 and v["max_slip"] < 0.005
    first, first_hzd = v["table"]["time"][0], v["table"]["hzd_time"][0]
    assert abs(first - first_hzd) / first_hzd < 0.05
