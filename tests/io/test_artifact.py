"""HDF5 artifacts: provenance attributes, atomic writes, kind and schema checks."""

import json

import h5py
import pytest

from hzd_cli.errors import ArtifactError
from hzd_cli.io.artifact import (
    SCHEMA_VERSIONS,
    artifact_config,
    read_artifact,
    sha256_of,
    write_artifact,
)


def test_provenance_attributes(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("data")
    path = tmp_path / "a.h5"
    with write_artifact(path, "fit", config={"seed": 3, "subject": tmp_path}, inputs={"subject": src},
                        command_line="hzd fit in.txt") as h5:
        h5.create_dataset("x", data=[1, 2])
    with read_artifact(path, "fit") as h5:
        assert h5.attrs["schema_version"] == SCHEMA_VERSIONS["fit"]
        assert h5.attrs["command_line"] == "hzd fit in.txt"
        assert artifact_config(h5) == {"seed": 3, "subject": str(tmp_path)}
        assert json.loads(h5.attrs["inputs_json"])["subject"]["sha256"] == sha256_of(src)
        assert h5["x"][()].tolist() == [1, 2]


def test_failure_leaves_no_file(tmp_path):
    path = tmp_path / "a.h5"
    with pytest.raises(RuntimeError):
        with write_artifact(path, "fit", config={}) as h5:
            h5.create_dataset("x", data=[1])
            raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_failure_keeps_the_previous_artifact(tmp_path):
    path = tmp_path / "a.h5"
    with write_artifact(path, "fit", config={"v": 1}):
        pass
    with pytest.raises(RuntimeError):
        with write_artifact(path, "fit", config={"v": 2}):
            raise RuntimeError("boom")
    with read_artifact(path) as h5:
        assert artifact_config(h5) == {"v": 1}


def test_reader_rejects_other_kind_version_and_non_artifacts(tmp_path):
    path = tmp_path / "a.h5"
    with write_artifact(path, "fit", config={}):
        pass
    with pytest.raises(ArtifactError, match="'fit' artifact, expected 'optimize'"):
        with read_artifact(path, "optimize"):
            pass
    with h5py.File(path, "a") as h5:
        h5.attrs["schema_version"] = 99
    with pytest.raises(ArtifactError, match="schema version 99"):
        with read_artifact(path):
            pass
    plain = tmp_path / "plain.h5"
    with h5py.File(plain, "w"):
        pass
    with pytest.raises(ArtifactError, match="not an hzd artifact"):
        with read_artifact(plain):
            pass
    text = tmp_path / "t.h5"
    text.write_text("hello")
    with pytest.raises(ArtifactError, match="not an HDF5 file"):
        with read_artifact(text):
            pass
