"""hzd plot as a user calls it: --json, the default folder, artifacts it must refuse, bad options."""

from __future__ import annotations

import json
from pathlib import Path

import h5py
import numpy as np
import pytest

from hzd_cli.io.artifact import write_artifact
from tests.support.figures import ARTIFACTS_GROUP, plot

pytestmark = pytest.mark.xdist_group(ARTIFACTS_GROUP)


def test_json_lists_the_files_written(artifacts, tmp_path):
    result = plot(artifacts["stability"], "-o", tmp_path, "--json", "--dpi", "80")
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["kind"] == "stability"
    assert [Path(f).name for f in summary["files"]] == ["stability_eigenvalues.png"]
    assert all(Path(f).is_file() for f in summary["files"])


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
