"""hzd fit: recovery of known parameters, the CLI as a user calls it, and bad input."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import read_artifact
from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.model.outputs.walking_functions import CWF
from hzd_cli.stages.fit import FitResult, fit_subject
from tests.support.paths import REPO
from tests.support.synthetic import KNOWN, synthetic_subject


def test_recovers_known_parameters_from_noisy_outputs():
    subject = synthetic_subject(noise=0.002, seed=1)
    result = fit_subject(subject, COMBINATIONS["Y6"], "cwf", seed=0)
    assert result.fits["p_hip_lin"].params[0] == pytest.approx(KNOWN["v"], rel=0.01)
    for name in ("theta_hip", "theta_sk", "theta_nsk"):
        a = result.fits[name].params
        curve_true = CWF().value(result.t, KNOWN[name])
        assert np.max(np.abs(result.curve(name) - curve_true)) < 0.004, name
        assert a[1] == pytest.approx(KNOWN[name][1], rel=0.05), name
        assert result.fits[name].correlation > 0.99


def test_exact_data_is_fitted_exactly():
    subject = synthetic_subject(noise=0.0)
    result = fit_subject(subject, ("theta_sk", "theta_nsk"), "cwf")
    for name in ("theta_sk", "theta_nsk"):
        np.testing.assert_allclose(result.fits[name].params, KNOWN[name], rtol=1e-6, atol=1e-8)
        assert result.fits[name].cost < 1e-14


def test_ecwf_is_never_worse_than_cwf():
    subject = synthetic_subject(noise=0.004, seed=5)
    cwf = fit_subject(subject, ("theta_hip", "theta_sk", "theta_nsk"), "cwf")
    ecwf = fit_subject(subject, ("theta_hip", "theta_sk", "theta_nsk"), "ecwf")
    for name in cwf.fits:
        assert ecwf.fits[name].cost <= cwf.fits[name].cost * (1 + 1e-9), name


@pytest.mark.parametrize("name", ["cwf", "ecwf"])
def test_a_constant_reference_is_fitted_by_a_decaying_function(name):
    """Zhao's upright torso (theta_tor = 0, no trunk markers): every decay rate fits a constant,
    but a growing one (the first grid point, a4 = -8) made the torso's a1 amplify by e^(8 tau)."""
    from hzd_cli.model.outputs.function_fit import fit_function
    from hzd_cli.model.outputs.walking_functions import walking_function
    fn = walking_function(name)
    t = np.linspace(0.0, 0.55, 60)
    for value in (0.0, 0.3):
        fit = fit_function(fn, t, np.full(t.size, value))
        assert np.allclose(fn.value(t, fit.params), value, atol=1e-14)
        assert fit.params[3] > 0.0
        sensitivity = np.abs(fn.gradient(t, fit.params))
        assert np.max(sensitivity[:, [0, 2]]) <= 1.0 + 1e-12     # exp(-a4 t) (cos, sin)
        assert np.max(sensitivity) <= 2.0                       # no exponential growth anywhere


def test_same_seed_same_result():
    subject = synthetic_subject(noise=0.003, seed=2)
    a = fit_subject(subject, ("theta_sk",), "cwf", seed=7).fits["theta_sk"].params
    b = fit_subject(subject, ("theta_sk",), "cwf", seed=7).fits["theta_sk"].params
    np.testing.assert_array_equal(a, b)


def test_cli_end_to_end_writes_an_artifact_that_round_trips(synthetic_csv, tmp_path):
    out = tmp_path / "fit.h5"
    result = CliRunner().invoke(hzd, ["fit", str(synthetic_csv), "--outputs", "Y6", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert set(summary["outputs"]) == set(COMBINATIONS["Y6"])
    back = FitResult.read(out)
    assert back.cost == pytest.approx(summary["cost"])
    np.testing.assert_array_equal(back.fits["theta_sk"].params, summary["outputs"]["theta_sk"]["params"])
    with read_artifact(out, "fit") as h5:
        assert "outputs: Y6" in h5.attrs["config_yaml"]
        assert h5.attrs["package_version"] and h5.attrs["created"] and "command_line" in h5.attrs
        assert json.loads(h5.attrs["inputs_json"])["subject"]["sha256"]


def test_cli_prints_a_table(synthetic_csv, tmp_path):
    result = CliRunner().invoke(hzd, ["fit", str(synthetic_csv), "-o", str(tmp_path / "f.h5")])
    assert result.exit_code == 0, result.output
    assert "theta_nsk" in result.output and "cor." in result.output


def test_yaml_config_and_flag_precedence(synthetic_csv, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"fit-human:\n  subject: {synthetic_csv}\n  outputs: Y3\n  function: cwf\n")
    out = tmp_path / "f.h5"
    result = CliRunner().invoke(hzd, ["fit", "--config", str(cfg), "--outputs", "theta_sk", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    assert list(json.loads(result.output)["outputs"]) == ["theta_sk"]


BAD_CSV = {
    "misnamed column": ("t,theta_sf,theta_sk,theta_hips,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.1,0.1,0.1,0.1,0.1\n",
                        "theta_hips"),
    "missing column": ("t,theta_sf,theta_sk,theta_hip\n0,0.1,0.1,0.1\n0.1,0.1,0.1,0.1\n", "theta_nsk"),
    "duplicated time": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0,0.1,0.1,0.1,0.1\n",
                        "line"),
    "decreasing time": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.2,0.1,0.1,0.1,0.1\n"
                        "0.1,0.1,0.1,0.1,0.1\n", "line"),
    "nan": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.1,nan,0.1,0.1,0.1\n", "theta_sf"),
    "infinite": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.1,0.1,inf,0.1,0.1\n", "theta_sk"),
    "degrees": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,20,5,25,10\n0.1,15,6,20,30\n", "degrees"),
    "too few samples": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.1,0.2,0.1,0.2,0.1\n"
                        "0.2,0.1,0.1,0.1,0.3\n", "samples"),
    "not a number": ("t,theta_sf,theta_sk,theta_hip,theta_nsk\n0,0.1,0.1,0.1,0.1\n0.1,abc,0.1,0.1,0.1\n", "abc"),
}
META = ("# subject: s\n# source: x\n# licence: x\n# walking_speed_m_s: 1.0\n# thigh_length_m: 0.4\n"
        "# calf_length_m: 0.4\n# height_m: 1.7\n# height_source: nominal\n# mass_kg: 70\n# mass_source: nominal\n")


@pytest.mark.parametrize("case", list(BAD_CSV))
def test_bad_subject_file_is_one_clear_error_and_writes_nothing(case, tmp_path):
    body, expected = BAD_CSV[case]
    path = tmp_path / "bad.csv"
    path.write_text(META + body)
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["fit", str(path), "-o", str(out)])
    assert result.exit_code != 0
    assert str(path) in result.output and expected in result.output, result.output
    assert result.output.count("error:") == 1
    assert not out.exists() and not list(tmp_path.glob("*.h5"))


@pytest.mark.parametrize("text,expected", [
    ("", "empty"),
    ("# subject: s\n", "missing"),
    (META.replace("# thigh_length_m: 0.4\n", "# thigh_length_m: 40\n") + "t,theta_sf,theta_sk,theta_hip,theta_nsk\n",
     "thigh_length_m"),
])
def test_bad_metadata_or_empty_file(text, expected, tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    result = CliRunner().invoke(hzd, ["fit", str(path), "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0 and expected in result.output and str(path) in result.output


def test_yaml_with_unknown_key_names_the_key(synthetic_csv, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("fit-human:\n  outputz: Y1\n")
    result = CliRunner().invoke(hzd, ["fit", str(synthetic_csv), "--config", str(cfg), "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0
    assert "fit-human.outputz" in result.output and str(cfg) in result.output
    assert not (tmp_path / "x.h5").exists()


@pytest.mark.parametrize("yaml_text,key", [
    ("fit-human:\n  seed: seven\n", "fit-human.seed"),
    ("fit-human:\n  function: spline\n", "fit-human.function"),
    ("fit-humans:\n  seed: 1\nsimulate: {}\n", "fit-humans"),
])
def test_yaml_with_wrong_type_names_the_key(yaml_text, key, synthetic_csv, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(yaml_text)
    result = CliRunner().invoke(hzd, ["fit", str(synthetic_csv), "--config", str(cfg), "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0 and key in result.output, result.output


def test_unknown_output_selection(synthetic_csv, tmp_path):
    result = CliRunner().invoke(hzd, ["fit", str(synthetic_csv), "--outputs", "Y9", "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0 and "outputs" in result.output


SHIPPED = sorted((REPO / "data").glob("subject*.csv"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_real_subjects_through_the_cli(path, tmp_path):
    """Measured on the shipped subjects: CWF correlations >= 0.99 except the stance knee (CWF >= 0.92,
    ECWF >= 0.99), and the ECWF never worse than the CWF."""
    runner = CliRunner()
    cwf = runner.invoke(hzd, ["fit", str(path), "--json", "-o", str(tmp_path / "c.h5")])
    ecwf = runner.invoke(hzd, ["fit", str(path), "--function", "ecwf", "--json", "-o", str(tmp_path / "e.h5")])
    assert cwf.exit_code == 0 and ecwf.exit_code == 0, cwf.output + ecwf.output
    c, e = json.loads(cwf.output)["outputs"], json.loads(ecwf.output)["outputs"]
    for name in ("p_hip", "p_hip_lin", "m_nsl", "m_nsl_lin", "theta_hip", "theta_nsk"):
        assert c[name]["correlation"] >= 0.99, name
    assert c["theta_sk"]["correlation"] >= 0.92 and e["theta_sk"]["correlation"] >= 0.99
    for name in c:
        assert e[name]["cost"] <= c[name]["cost"] * (1 + 1e-9) + 1e-15, name


def test_stance_ankle_output_is_one_more_definition_on_human_and_robot():
    """theta_sa (Zhao Ex. 9) evaluates on the human data (foot and shank pitches) and on AMBER2 with jets."""
    from hzd_cli.io.robot_library import load_robot
    from hzd_cli.io.subject_csv import read_subject_csv
    from hzd_cli.model.outputs.definitions import output
    from hzd_cli.model.outputs.human_kinematics import HumanKinematics
    from hzd_cli.model.robot.kinematics import RobotKinematics
    subject = read_subject_csv(REPO / "data" / "subject1.csv")
    human = output("theta_sa")(HumanKinematics.of_subject(subject))
    np.testing.assert_allclose(human, subject.angles["stance_foot_pitch"] - subject.angles["theta_sf"])
    amber = load_robot("amber2")
    q = amber.configuration(amber.description.guard_seed)
    jet = output("theta_sa")(RobotKinematics(amber, q, np.zeros(amber.nv)))
    h = 1e-6
    fd = [(output("theta_sa")(RobotKinematics(amber, q + h * e, np.zeros(amber.nv))).value
           - output("theta_sa")(RobotKinematics(amber, q - h * e, np.zeros(amber.nv))).value) / (2 * h)
          for e in np.eye(amber.nq)]
    np.testing.assert_allclose(jet.J, fd, atol=1e-8)
