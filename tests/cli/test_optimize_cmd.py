"""hzd optimize as a user calls it: problems it cannot solve and missing options are one clear
error, and no artifact is written."""

from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


@pytest.mark.slow
def test_an_unsolved_collocation_problem_fails_with_the_domain_and_no_artifact(tmp_path: Path):
    """One IPOPT iteration from the fit solves nothing: the error names the domain and the rows, for
    the subject's fit and for the reference subject's design tried after it, and nothing is written."""
    out = tmp_path / "amber2.optimize.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), "--robot", "amber2", "--from-scratch",
                                      "--max-iterations", "1", "--workers", "1", "-o", str(out)])
    assert result.exit_code != 0
    assert "domain 'post_impact'" in result.output and "Maximum_Iterations_Exceeded" in result.output
    assert "RC3" in result.output and "Traceback" not in result.output
    assert not out.exists()


def test_no_iteration_is_refused_for_collocation_before_any_work(tmp_path: Path):
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "amber2", "--max-iterations", "0", "-o", str(out)])
    assert result.exit_code != 0 and "max_iterations" in result.output and "at least 1" in result.output
    assert not out.exists()


@pytest.mark.slow
@pytest.mark.filterwarnings("error::RuntimeWarning")        # IPOPT's far trial points print no numpy warning
def test_impossible_step_time_is_a_clear_error_and_writes_nothing(tmp_path):
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), "-o", str(out), "--starts", "1",
                                      "--max-step-time", "0.0005"])
    assert result.exit_code != 0
    assert "single_support" in result.output and "tau(vartheta) <= max step time" in result.output
    assert not out.exists()


def test_optimize_without_a_subject_names_the_option(tmp_path):
    """A robot built from a subject (the kneed biped, whose YAML names no reference subject) needs
    --subject: one error naming it, no artifact (AMBER2 takes its YAML's subject: instead)."""
    out = tmp_path / "x.h5"
    result = CliRunner().invoke(hzd, ["optimize", "-o", str(out)])
    assert result.exit_code != 0 and "subject" in result.output
    assert not out.exists()


@pytest.mark.parametrize("speed", ["0", "-0.3", "nan"])
def test_a_strike_speed_not_above_zero_is_refused_before_any_work(tmp_path, speed):
    out = tmp_path / "x.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "bolt", "--subject", str(SUBJECT), "--strike-speed",
                                      speed, "-o", str(out)])
    assert result.exit_code != 0 and "strike-speed" in result.output and "> 0" in result.output
    assert "Traceback" not in result.output and not out.exists()


def test_a_strike_speed_below_the_transversality_margin_is_refused_before_solving(tmp_path):
    """0.005 m/s is > 0 but below the guard's 0.01 m/s downward crossing: no strike could meet both."""
    out = tmp_path / "x.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "bolt", "--subject", str(SUBJECT), "--strike-speed",
                                      "0.005", "-o", str(out)])
    assert result.exit_code != 0 and "strike_speed" in result.output.replace("-", "_")
    assert "transversality" in result.output and "Traceback" not in result.output and not out.exists()


def test_an_unsolved_collocation_problem_names_its_domain_and_writes_nothing(tmp_path):
    """Direct collocation stopped after 3 IPOPT iterations: the violated rows and their domain in
    one error, exit non-zero, no artifact."""
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), "--actuation", "under",
                                      "--method", "collocation", "--intervals", "4", "--max-iterations", "3",
                                      "-o", str(out)])
    assert result.exit_code != 0
    assert "domain 'single_support'" in result.output and "not solved" in result.output
    assert "Traceback" not in result.output and not out.exists()


def test_an_output_the_robot_cannot_evaluate_is_named_before_any_work(tmp_path):
    """Bolt has point feet: theta_nsf (the swing foot's pitch) is refused naming the output, the
    foot and the robot YAML, exit non-zero, no artifact, no traceback."""
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "bolt", "--actuation", "under", "--subject", str(SUBJECT),
                                      "--outputs", "p_hip,m_nsl,theta_sk,theta_nsk,theta_nsf", "-o", str(out)])
    assert result.exit_code != 0
    assert "theta_nsf" in result.output and "swing_foot" in result.output and "bolt/robot.yaml" in result.output
    assert "Traceback" not in result.output and not out.exists()


def test_too_few_outputs_for_the_actuators_is_named_before_any_work(tmp_path):
    """Bolt's four hip and knee actuators with Y1's three position outputs (given instead of its
    YAML's, which add the torso) would leave its torso outside the zero dynamics: one error
    naming the counts, no artifact."""
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "bolt", "--actuation", "under", "--subject", str(SUBJECT),
                                      "--outputs", "Y1", "--method", "theorem1", "-o", str(out)])
    assert result.exit_code != 0
    assert "3 controlled outputs" in result.output and "4 actuators" in result.output
    assert "Traceback" not in result.output and not out.exists()


@pytest.mark.parametrize("args, words", [
    (["--actuation", "under", "--max-eigenvalue", "0.5"], ["max_eigenvalue", "collocation method only", "theorem1"]),
    (["--actuation", "full", "--method", "collocation", "--max-eigenvalue", "0.5"],
     ["max_eigenvalue", "unactuated degree of freedom"]),
    (["--actuation", "under", "--method", "collocation", "--max-eigenvalue", "1"], ["max-eigenvalue", "< 1"]),
])
def test_a_max_eigenvalue_that_cannot_apply_is_one_error_and_no_artifact(tmp_path, args, words):
    """Another method would ignore it, a fully actuated gait has no closed-form restricted map, and an
    eigenvalue of 1 is not stable."""
    out = tmp_path / "x.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), *args, "-o", str(out)])
    assert result.exit_code != 0 and all(w in result.output for w in words), result.output
    assert "Traceback" not in result.output and not out.exists()
