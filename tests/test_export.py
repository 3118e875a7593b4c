"""hzd export-trajectory: the PHZD reconstruction (43)+(53), its formats, and PD tracking of it."""

import csv
import json

import h5py
import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.io.trajectory_file import read_trajectory
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO


@pytest.fixture(scope="module")
def gait(tmp_path_factory):
    out = tmp_path_factory.mktemp("gait") / "gait.h5"
    run_optimize(OptimizeConfig(subject=REPO / "data" / "subject1.csv", starts=1, output=out))
    return out


@pytest.fixture(scope="module")
def exported(gait, tmp_path_factory):
    folder = tmp_path_factory.mktemp("traj")
    runner = CliRunner()
    files = {}
    for fmt in ("h5", "csv", "yaml"):
        result = runner.invoke(hzd, ["export-trajectory", str(gait), "--format", fmt, "--rate", "400",
                                     "-o", str(folder / f"traj.{fmt}"), "--json"])
        assert result.exit_code == 0, result.output
        files[fmt] = json.loads(result.output)
    return files


def test_trajectory_reproduces_the_outputs_at_the_samples(exported):
    assert exported["h5"]["max_output_error"] < 1e-8
    assert exported["h5"]["method"].startswith("reconstruction")


def test_formats_round_trip_and_load_without_hzd(exported):
    h5_path = exported["h5"]["files"]["artifact"]
    with h5py.File(h5_path) as f:
        q_h5, t_h5 = f["q"][()], f["t"][()]
        joints = [s.decode() for s in f["coordinates"][()]]
    with open(exported["csv"]["files"]["csv"], newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:3] == ["t [s]", "tau [s]", "base_x [m]"]
    q_csv = np.array(rows[1:], dtype=float)[:, 2:2 + len(joints)]
    data = yaml.safe_load(open(exported["yaml"]["files"]["yaml"]))
    q_yaml = np.array([data["samples"]["positions"][j] for j in joints]).T
    np.testing.assert_allclose(q_csv, q_h5, rtol=1e-10, atol=1e-11)
    np.testing.assert_array_equal(q_yaml, q_h5)
    for fmt in ("h5", "csv", "yaml"):
        path = exported[fmt]["files"].get(fmt if fmt != "h5" else "artifact")
        back = read_trajectory(path)
        np.testing.assert_allclose(back.q, q_h5, rtol=1e-10, atol=1e-11)
        np.testing.assert_allclose(back.t, t_h5, rtol=1e-10, atol=1e-12)
    assert data["relabel"] == [["left_thigh_pitch", "right_thigh_pitch"], ["left_knee", "right_knee"]]


def test_reconstruction_matches_the_simulated_gait(gait, exported):
    """(43) with the closed-form hip evolution (53) is the IO controller's motion on PZ."""
    traj = read_trajectory(exported["h5"]["files"]["artifact"])
    spec = load_gait(gait)
    loop = closed_loop_of(spec)
    seg = Simulator(loop, Tolerances(1e-11, 1e-11), samples_per_second=400.0).run(
        start_state(spec, loop), 1).segments[0]
    n = loop.n
    assert seg.t[-1] - seg.t[0] == pytest.approx(traj.step_time, abs=1e-7)
    np.testing.assert_allclose(seg.x[:, n:][:, 2:], traj.v[:, 2:], atol=2e-5)
    np.testing.assert_allclose(seg.x[:, 2:n], traj.q[:, 2:], atol=1e-6)


@pytest.mark.parametrize("feedforward", [True, False], ids=["pd+feedforward", "pure-pd-(54)"])
def test_pd_tracking_walks(gait, exported, feedforward, tmp_path):
    args = ["simulate", str(gait), "--controller", "pd", "--trajectory", exported["h5"]["files"]["artifact"],
            "--steps", "3", "-o", str(tmp_path / "pd.h5"), "--json"]
    # Zhao's pure PD law needs stiffer gains than PD with the nominal torques fed forward
    extra = [] if feedforward else ["--no-feedforward", "--kp", "3000", "--kd", "150"]
    result = CliRunner().invoke(hzd, args + extra)
    assert result.exit_code == 0, result.output
    m = json.loads(result.output)
    assert m["steps"] == 3 and m["contact_violations"] == 0
    bound = 1e-6 if feedforward else 0.2
    assert max(m["tracking_rms"].values()) < bound


def test_pd_needs_a_matching_trajectory(gait, tmp_path):
    result = CliRunner().invoke(hzd, ["simulate", str(gait), "--controller", "pd", "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0 and "--trajectory" in result.output
    assert not (tmp_path / "x.h5").exists()
