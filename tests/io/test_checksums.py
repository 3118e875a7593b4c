"""Artifacts prove their integrity: a byte changed in a dataset or an attribute is refused, naming it."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from hzd_cli.errors import ArtifactError
from hzd_cli.io.artifact import read_artifact, write_artifact
from hzd_cli.io.checksums import CHECKSUMS_ATTR

VALUES = np.linspace(0.0, 1.0, 4000)
NOTE = "a long attribute text " * 20


def _artifact(path):
    with write_artifact(path, "fit", config={"a": 1}) as h5:
        h5.create_group("outputs").create_dataset("values", data=VALUES)
        h5["outputs"].attrs["note"] = NOTE
        h5.create_dataset("names", data=["x", "y"], dtype=h5py.string_dtype())
    return path


def _replace(path, old: bytes, new: bytes):
    data = path.read_bytes()
    at = data.index(old)
    path.write_bytes(data[:at] + new + data[at + len(old):])


def _refused(path, match: str) -> None:
    with pytest.raises(ArtifactError, match=match):
        with read_artifact(path, "fit"):
            pass


def test_an_intact_artifact_reads(tmp_path):
    with read_artifact(_artifact(tmp_path / "a.h5"), "fit") as h5:
        assert np.array_equal(h5["outputs/values"][()], VALUES) and CHECKSUMS_ATTR in h5.attrs


def test_a_byte_changed_in_a_dataset_is_refused_naming_it(tmp_path):
    path = _artifact(tmp_path / "a.h5")
    _replace(path, VALUES[2000:2001].tobytes(), np.array([7.0]).tobytes())
    _refused(path, "dataset '/outputs/values' does not match")


def test_a_byte_changed_in_an_attribute_is_refused_naming_it(tmp_path):
    path = _artifact(tmp_path / "a.h5")
    _replace(path, b"a long attribute text a long", b"a long attribute TEXT a long")
    _refused(path, "attribute '/outputs@note'")


def test_an_artifact_without_checksums_is_refused(tmp_path):
    path = _artifact(tmp_path / "a.h5")
    with h5py.File(path, "r+") as h5:
        del h5.attrs[CHECKSUMS_ATTR]
    _refused(path, "no checksums")


def test_an_added_dataset_is_refused(tmp_path):
    path = _artifact(tmp_path / "a.h5")
    with h5py.File(path, "r+") as h5:
        h5.create_dataset("extra", data=[1.0])
    _refused(path, "'/extra' was not written by hzd")
