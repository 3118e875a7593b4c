"""hzd robot build / show as a user calls them."""

import json

import numpy as np
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import read_artifact
from hzd_cli.io.robot_library import load_robot
from tests.support.paths import REPO


def test_build_writes_a_urdf_and_yaml_usable_as_robot(tmp_path):
    result = CliRunner().invoke(hzd, ["robot", "build", "--subject", str(REPO / "data" / "subject3.csv"), "-o",
                                      str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    files = json.loads(result.output)["files"]
    robot = load_robot(files["urdf"])                                 # the URDF with its YAML beside it
    assert robot.total_mass == np.float64(70.0) or abs(robot.total_mass - 70.0) < 1e-9
    assert abs(robot.lengths["thigh"] - 0.4017) < 1e-4
    with read_artifact(files["artifact"], "robot") as h5:
        assert "m_hip" in h5.attrs["parameters_yaml"]


def test_build_needs_exactly_one_source(tmp_path):
    result = CliRunner().invoke(hzd, ["robot", "build", "-o", str(tmp_path)])
    assert result.exit_code != 0 and "--subject" in result.output
    assert not list(tmp_path.iterdir())


def test_show_lists_domain_cycles_with_actuation_types():
    result = CliRunner().invoke(hzd, ["robot", "show", "amber2", "--json"])
    assert result.exit_code == 0, result.output
    cycles = json.loads(result.output)["cycles"]
    kinds = [d["actuation"] for d in next(iter(cycles.values()))]
    assert kinds == ["over", "full", "under"]
