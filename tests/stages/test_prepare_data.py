"""The prepare-data stage: the subject file does not depend on the lab's orientation."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.subject_csv import read_subject_csv
from tests.support.raw_data import WBDS01, run, write_fukuchi


def test_rotated_trial_gives_the_same_subject_file(tmp_path: Path) -> None:
    trial = read_marker_trial(WBDS01)
    c, s = np.cos(0.9), np.sin(0.9)
    rotation = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    rotated = {name: xyz @ rotation.T + [2.0, 0.0, -3.0] for name, xyz in trial.markers.items()}
    turned = write_fukuchi(tmp_path / "WBDS01walkO01Cmkr.txt", np.round(trial.time, 3), rotated)
    for name, raw in (("a", WBDS01), ("b", turned)):
        assert run(raw, "-o", tmp_path / f"{name}.csv").exit_code == 0
    a, b = read_subject_csv(tmp_path / "a.csv"), read_subject_csv(tmp_path / "b.csv")
    np.testing.assert_allclose(a.t, b.t, atol=1e-6)
    for name in a.angles:
        np.testing.assert_allclose(a.angles[name], b.angles[name], atol=1e-5, err_msg=name)
    for key in ("steps_averaged", "walking_speed_m_s", "thigh_length_m", "calf_length_m", "events"):
        assert a.metadata[key] == b.metadata[key]
