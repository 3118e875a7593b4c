"""The PHZD chain through the CLI: optimize, simulate and stability on subject 1's gait, and the
under-actuated gait of Ames Sect. 6 from optimize to stability."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO

#: Every test here takes more than 10 s (docs/testing.md).
pytestmark = pytest.mark.slow

SUBJECT = REPO / "data" / "subject1.csv"


def test_cli_optimize_simulate_stability_end_to_end(optimized, tmp_path):
    _, path = optimized
    runner = CliRunner()
    sim = runner.invoke(hzd, ["simulate", str(path), "--steps", "10", "-o", str(tmp_path / "s.h5"), "--json"])
    assert sim.exit_code == 0, sim.output
    m = json.loads(sim.output)
    assert m["steps"] == 10 and m["max_abs_y2"] < 1e-5
    assert abs(m["y1_before_impact"][-1]) < 1e-6                  # y1 converges within every step
    assert m["contact_violations"] == 0
    st = runner.invoke(hzd, ["stability", str(path), "-o", str(tmp_path / "st.h5"), "--json"])
    assert st.exit_code == 0, st.output
    s = json.loads(st.output)
    assert s["stable"] and s["max_magnitude"] < 1
    assert s["distance_to_given_point"] < 1e-6
    assert s["contraction_of_perturbed_simulation"] < 1


def test_under_actuated_gait_is_periodic_and_stable(tmp_path):
    """Ames Sect. 6: without ankle torque the optimizer's point is a fixed point of a stable orbit.
    SLSQP converges (in the damped-limit variables; in Ames's (a2, a3) it ran to its 200-iteration
    limit) to the infimum 4.466386, which the cost reaches along a2 a3 = 9.42 as a2 -> 0 (the rows met
    by Gauss-Newton at a2 = 1e-3, docs/performance.md)."""
    out = tmp_path / "under.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, actuation="under", starts=1, output=out))
    assert result.result.success and result.result.message == "Optimization terminated successfully"
    assert abs(result.result.cost - 4.466386) < 1e-4 and result.result.iterations < 100
    runner = CliRunner()
    st = runner.invoke(hzd, ["stability", str(out), "-o", str(tmp_path / "st.h5"), "--json", "--no-verify"])
    assert st.exit_code == 0, st.output
    s = json.loads(st.output)
    assert s["stable"] and s["distance_to_given_point"] < 1e-6


def test_an_under_actuated_gait_of_subject_7_within_the_rate_bounds_walks(tmp_path):
    """Subject 7 without ankle torque: without the bound on the walking functions' rates SLSQP put a
    888 rad/s oscillation into the stance knee that pulls the foot off the ground 2 ms into the step,
    and the stage refused it; with it the gait passes the stage's simulated step and is stable."""
    from hzd_cli.model.optimization.phzd_problem import MAX_RATE
    out = tmp_path / "under7.h5"
    result = run_optimize(OptimizeConfig(subject=REPO / "data" / "subject7.csv", actuation="under", output=out))
    assert result.result.success and out.is_file()
    for params in result.spec.gait.params.values():
        assert np.all(np.abs(params[[1, 3]]) <= MAX_RATE + 1e-9)
    st = CliRunner().invoke(hzd, ["stability", str(out), "-o", str(tmp_path / "st.h5"), "--json", "--no-verify"])
    assert st.exit_code == 0, st.output
    assert json.loads(st.output)["stable"]


def test_an_under_actuated_hip_is_not_let_stop_mid_step(tmp_path):
    """tau is the hip's travel over v_hip, not a time. Without the step-time row subject 4's design met every
    other row with a hip that nearly stopped mid-step: a 2.13 s step against the human's 0.50 s. The row
    (at most MAX_STEP_TIME_RATIO t^H[K]) is imposed once the solution is too slow, and the design's step,
    simulated, lasts what the zero dynamics say."""
    from hzd_cli.stages.optimize_theorem1 import MAX_STEP_TIME_RATIO
    out = tmp_path / "under4.h5"
    result = run_optimize(OptimizeConfig(subject=REPO / "data" / "subject4.csv", actuation="under", output=out))
    assert result.result.success and out.is_file()
    assert result.simulated_step_time <= MAX_STEP_TIME_RATIO * result.data.duration + 1e-3
    assert result.simulated_step_time > result.result.point.tau_end      # the hip's speed is not held


def test_an_under_actuated_swing_foot_stays_off_the_ground_between_clearance_checks(tmp_path):
    """Checked 5 % of the step apart, subject 11's under-actuated swing foot stood 0.1 mm above the ground
    at 80 % and 85 % and went through it between them, so the simulated step ended at 80 % and the stage
    refused it; checked 1 % apart the design walks (its simulated step returns to x^-). With the floor
    MID_STEP_CLEARANCE 4 f (1 - f) its foot no longer grazes the ground mid-step (0.17 mm without it)."""
    from hzd_cli.model.dynamics.hybrid_system import HybridSystem
    from hzd_cli.model.optimization.phzd_problem import DENSE_FRACTIONS, clearance_floor
    from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
    out = tmp_path / "under11.h5"
    result = run_optimize(OptimizeConfig(subject=REPO / "data" / "subject11.csv", actuation="under", output=out))
    assert result.result.success and result.simulated_difference < 1e-5
    constraints = PHZDConstraints(HybridSystem(result.spec.robot.build(), "under"))
    heights, _ = constraints.swing_clearance(result.result.gait, result.result.point, DENSE_FRACTIONS)
    assert np.min(heights - clearance_floor(DENSE_FRACTIONS)) > -1e-8
    middle = (DENSE_FRACTIONS > 0.3) & (DENSE_FRACTIONS < 0.9)
    assert np.min(heights[middle]) > 2e-3
