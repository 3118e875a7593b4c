"""hzd slip as a user calls it: --json and --search, a YAML section, an unstable gait, bad input."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import read_artifact


def test_cli_end_to_end_with_json_and_search(tmp_path):
    out = tmp_path / "geyer.h5"
    args = ["slip", "--mass", "80", "--stiffness", "20000", "--rest-length", "1", "--energy", "840", "--search",
            "--angle-min", "67", "--angle-max", "71", "--rate", "200", "-o", str(out), "--json"]
    result = CliRunner().invoke(hzd, args)
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["stable"] and summary["touchdown_angle"] == 71.0 and summary["searched_angles"] == 5
    assert summary["spectral_radius"] < 1 and summary["artifact"] == str(out)
    with read_artifact(out, "slip") as h5:
        assert list(h5["search/touchdown_angle_deg"][()]) == [67.0, 68.0, 69.0, 70.0, 71.0]
        assert np.all(np.diff(h5["search/spectral_radius"][()]) < 0)       # more stable towards 71 deg
        t = h5["trajectory/t"][()]
        assert t[1] - t[0] == pytest.approx(1 / 200) and h5.attrs["step_time"] == pytest.approx(t[-1])


def test_yaml_section_and_unstable_gait_error(tmp_path):
    config = tmp_path / "slip.yaml"
    config.write_text("slip:\n  mass: 80\n  stiffness: 20000\n  rest-length: 1\n  touchdown-angle: 69\n"
                      "  energy: 820\n")
    out = tmp_path / "unstable.h5"
    result = CliRunner().invoke(hzd, ["slip", "--config", str(config), "-o", str(out)])
    assert result.exit_code != 0 and "unstable" in result.output and "1.1598" in result.output
    assert not out.exists()
    result = CliRunner().invoke(hzd, ["slip", "--config", str(config), "--allow-unstable", "-o", str(out)])
    assert result.exit_code == 0 and "UNSTABLE" in result.output and out.exists()


@pytest.mark.parametrize("args, option", [
    (["--stiffness", "-5"], "stiffness"),
    (["--touchdown-angle", "95"], "touchdown-angle"),
    (["--touchdown-angle", "0"], "touchdown-angle"),
    (["--search", "--touchdown-angle", "70"], "touchdown-angle"),
    (["--mass", "0"], "mass"),
    (["--energy", "800", "--speed", "1"], "energy"),
])
def test_bad_input_is_one_clear_error(tmp_path, args, option):
    out = tmp_path / "bad.h5"
    result = CliRunner().invoke(hzd, ["slip", *args, "-o", str(out)])
    assert result.exit_code != 0
    errors = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and f"'{option}'" in errors[0], result.output
    assert not out.exists() and not list(tmp_path.iterdir())
