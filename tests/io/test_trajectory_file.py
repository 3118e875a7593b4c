"""Exported trajectory files: HDF5, CSV and YAML hold the same samples, read without hzd and by
:func:`hzd_cli.io.trajectory_file.read_trajectory`."""

import csv

import h5py
import numpy as np
import yaml

from hzd_cli.io.trajectory_file import read_trajectory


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
