"""hzd fit as a user calls it: the artifact, the table, YAML and flags, bad input, real subjects."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import read_artifact
from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.stages.fit import FitResult
from tests.support.paths import REPO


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
