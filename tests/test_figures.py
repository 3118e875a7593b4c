"""hzd plot: the figures of every artifact kind, the GIF, --json, and artifacts it must refuse."""

from __future__ import annotations

import json
import struct
from dataclasses import replace
from pathlib import Path

import h5py
import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import write_artifact
from hzd_cli.stages.figures.outputs import SD_LABEL, angle_sd
from hzd_cli.stages.figures.simulation import plot_torques_forces
from hzd_cli.stages.figures.stability import plot_eigenvalues
from hzd_cli.stages.figures.style import symbol
from hzd_cli.stages.figures.walk import read_walk
from hzd_cli.stages.fit import FitConfig, run_fit
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.stability import StabilityConfig, run_stability
from tests.support.paths import REPO
from tests.support.synthetic import synthetic_subject

SUBJECT = REPO / "data" / "subject1.csv"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
EXPECTED = {
    "fit": {"fit_outputs.png"},
    "optimize": {"optimize_outputs.png"},
    "simulate": {"simulate_outputs.png", "simulate_phase.png", "simulate_tiles.png", "simulate_torques.png"},
    "stability": {"stability_eigenvalues.png"},
}


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory) -> dict[str, Path]:
    """One small artifact of each kind, written by the stage functions."""
    d = tmp_path_factory.mktemp("artifacts")
    paths = {kind: d / f"{kind}.h5" for kind in EXPECTED}
    run_fit(FitConfig(subject=SUBJECT, starts=2, output=paths["fit"]))
    run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, output=paths["optimize"]))
    run_simulate(SimulateConfig(gait=paths["optimize"], steps=2, output=paths["simulate"]))
    run_stability(StabilityConfig(gait=paths["optimize"], verify=False, output=paths["stability"]))
    return paths


def plot(*args: str):
    return CliRunner().invoke(hzd, ["plot", *map(str, args)])


def png_size(path: Path) -> tuple[int, int]:
    """Width and height from a PNG's IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])


@pytest.mark.parametrize("kind", sorted(EXPECTED))
def test_each_kind_writes_its_png_files(artifacts, tmp_path, kind):
    out = tmp_path / kind
    result = plot(artifacts[kind], "-o", out)
    assert result.exit_code == 0, result.output
    assert {p.name for p in out.iterdir()} == EXPECTED[kind]
    for name in EXPECTED[kind]:
        path = out / name
        width, height = png_size(path)
        assert 600 <= width <= 4000 and 300 <= height <= 3000, (name, width, height)
        assert path.stat().st_size > 20_000, name  # a blank figure compresses to a few KiB
        assert str(path) in result.output
    assert len(result.output.strip().splitlines()) == len(EXPECTED[kind])


def test_json_lists_the_files_written(artifacts, tmp_path):
    result = plot(artifacts["stability"], "-o", tmp_path, "--json", "--dpi", "80")
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["kind"] == "stability"
    assert [Path(f).name for f in summary["files"]] == ["stability_eigenvalues.png"]
    assert all(Path(f).is_file() for f in summary["files"])


def test_gif_animates_all_simulated_steps(artifacts, tmp_path):
    result = plot(artifacts["simulate"], "-o", tmp_path, "--gif", "--json", "--dpi", "60")
    assert result.exit_code == 0, result.output
    files = [Path(f) for f in json.loads(result.stdout)["files"]]
    gif = tmp_path / "simulate_walk.gif"
    assert gif in files and gif.read_bytes()[:6] == b"GIF89a"
    with Image.open(gif) as im:
        assert 20 <= im.n_frames <= 100
        assert im.size[0] >= 300


def test_gif_of_another_kind_is_a_note_not_a_file(artifacts, tmp_path):
    result = plot(artifacts["fit"], "-o", tmp_path, "--gif")
    assert result.exit_code == 0, result.output
    assert "note: --gif" in result.output
    assert not list(tmp_path.glob("*.gif"))


def test_default_folder_is_named_after_the_artifact(artifacts, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = plot(artifacts["fit"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "out" / "figures" / "fit" / "fit_outputs.png").is_file()


def write_other_kind(path: Path) -> Path:
    with write_artifact(path, "trajectory", config={}) as h5:
        h5.create_dataset("t", data=np.zeros(3))
    return path


def write_unknown_kind(path: Path) -> Path:
    with h5py.File(path, "w") as h5:
        h5.attrs["hzd_kind"] = "bogus"
        h5.attrs["schema_version"] = 1
    return path


def write_plain_hdf5(path: Path) -> Path:
    with h5py.File(path, "w") as h5:
        h5.create_dataset("x", data=np.zeros(3))
    return path


@pytest.mark.parametrize("make, message", [
    (write_other_kind, "is a 'trajectory' artifact, expected 'fit' or 'optimize' or 'simulate' or 'stability'"),
    (write_unknown_kind, "is a 'bogus' artifact"),
    (write_plain_hdf5, "not an hzd artifact"),
    (lambda p: p.write_text("t,theta_sf\n0,0\n") and p, "not an HDF5 file"),
    (lambda p: p, "no such file"),
])
def test_refuses_what_it_cannot_plot_and_writes_nothing(tmp_path, make, message):
    artifact = make(tmp_path / "input.h5")
    out = tmp_path / "figures"
    result = plot(artifact, "-o", out)
    assert result.exit_code != 0
    assert "error:" in result.stderr and message in result.stderr, result.stderr
    assert "Traceback" not in result.output
    assert not out.exists()


def test_artifact_missing_a_dataset_is_an_error_not_a_traceback(artifacts, tmp_path):
    damaged = tmp_path / "damaged.h5"
    damaged.write_bytes(artifacts["stability"].read_bytes())
    with h5py.File(damaged, "a") as h5:
        del h5["eigenvalues"]
    result = plot(damaged, "-o", tmp_path / "figures")
    assert result.exit_code != 0 and "damaged" in result.stderr, result.output
    assert not (tmp_path / "figures").exists()


def test_bad_dpi_is_a_config_error(artifacts, tmp_path):
    result = plot(artifacts["fit"], "-o", tmp_path / "figures", "--dpi", "5")
    assert result.exit_code == 2 and "dpi" in result.stderr
    assert not (tmp_path / "figures").exists()


def test_sd_band_only_for_joint_angle_outputs():
    subject = synthetic_subject()
    sd = angle_sd(subject, ["p_hip", "m_nsl", "theta_hip", "theta_sk", "theta_nsk"])
    assert set(sd) == {"theta_hip", "theta_sk", "theta_nsk"}
    assert "joint-angle outputs only" in SD_LABEL


def test_figure_functions_take_plain_arrays(tmp_path):
    """An unstable spectrum on a linear axis, as a report generator would call it."""
    path = plot_eigenvalues(tmp_path / "eig.png", np.array([1.2, 0.5 + 0.3j, 0.5 - 0.3j]), title="test")
    assert png_size(path)[0] > 600


def test_symbols_follow_the_papers_notation():
    assert symbol("theta_sk") == r"$\theta_{\mathrm{sk}}$"
    assert symbol("p_hip_lin") == r"$\delta p_{\mathrm{hip}}$"
    assert symbol("theta_nsk", dot=True) == r"$\dot{\theta}_{\mathrm{nsk}}$"
    assert symbol("stance_knee") == "stance knee"


def test_multi_domain_steps_are_joined_with_gaps_for_what_a_domain_lacks(artifacts, tmp_path):
    """Each simulated step cut into two 'domains' with different actuators and contacts."""
    walk = read_walk(artifacts["simulate"])
    split = []
    for seg in walk.segments:
        h = seg.t.size // 2
        for part, name, extra in ((slice(0, h), "first", "toe"), (slice(h, None), "second", "heel")):
            split.append(replace(seg, domain=name, t=seg.t[part], actual=seg.actual[part], desired=seg.desired[part],
                                 velocity=seg.velocity[part], angle=seg.angle[part], rate=seg.rate[part],
                                 torque={"hip": seg.torque["hip"][part], extra: seg.torque["hip"][part]},
                                 normal={extra: seg.normal["stance_foot"][part]},
                                 points={r: p[part] for r, p in seg.points.items()}))
    walk.segments = split
    t, actual, desired = walk.run(1)
    assert t[0] == 0.0 and actual.shape == desired.shape == (t.size, len(walk.names))
    assert actual[0, 0] == 0.0  # the velocity-modulating output relative to the step's start
    torques = walk.channels(1, "torque")
    assert set(torques) == {"hip", "toe", "heel"}
    h = split[2].t.size
    assert np.isnan(torques["heel"][:h]).all() and np.isfinite(torques["toe"][:h]).all()
    assert [name for _, name in walk.domain_starts(1)] == ["first", "second"]
    times, frames, steps = walk.frames(10)
    assert times.size == 10 and set(steps) == {0, 1} and frames["hip"].shape == (10, 2)
    path = plot_torques_forces(tmp_path / "torques.png", t, torques, walk.channels(1, "normal"),
                               limits=walk.limits(), domains=walk.domain_starts(1), title="two domains")
    assert png_size(path)[0] > 600
