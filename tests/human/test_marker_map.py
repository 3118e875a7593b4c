"""Marker maps: presets, YAML checks, body points through a map, hip-centre regressions."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import ConfigError, InputDataError
from hzd_cli.human.body_points import body_points
from hzd_cli.human.hip_joint_centre import hip_centres, pelvis_frame
from hzd_cli.human.marker_map import parse_marker_map
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.marker_map_file import load_marker_map
from tests.support.paths import REPO

RAW = REPO / "data" / "raw"
WBDS01 = RAW / "fukuchi2018" / "WBDS01walkO01Cmkr.txt"
WALK1 = RAW / "bmclab" / "walk1.trc"
GOOD = {"pelvis": {"right_asis": "RASI", "left_asis": "LASI", "sacrum": "SACR"}, "hip_centre": "harrington",
        "right": {"knee": "RKNE", "ankle": "RANK", "heel": "RHEE", "toe": ["RTOE"]},
        "left": {"knee": "LKNE", "ankle": "LANK", "heel": "LHEE", "toe": "LTOE"}}


def test_medial_markers_give_joint_centres() -> None:
    """bmclab preset: knee = epicondyle midpoint, which lies medial of the lateral marker."""
    trial = read_marker_trial(WALK1)
    points, _, _ = body_points(trial, load_marker_map("bmclab"))
    np.testing.assert_allclose(points["R.knee"], 0.5 * (trial.markers["R.Knee"] + trial.markers["R.Knee.Medial"]))
    width = np.linalg.norm(trial.markers["R.Knee"] - trial.markers["R.Knee.Medial"], axis=1)
    assert 0.08 < np.median(width) < 0.16  # knee width plus two marker radii [m] (13.7 cm here)


@pytest.mark.parametrize("edit, key", [
    (lambda m: m["right"].pop("heel"), "right.heel"),
    (lambda m: m["left"].update(toe=[]), "left.toe"),
    (lambda m: m["right"].update(knees="RKNE"), "right.knees"),
    (lambda m: m.update(hip_centre="davis"), "hip_centre"),
    (lambda m: m["pelvis"].pop("sacrum"), "pelvis"),
    (lambda m: m["right"].update(thigh_cluster=["A", "B"]), "right.thigh_cluster"),
    (lambda m: m["pelvis"].update(right_asis=3), "pelvis.right_asis"),
])
def test_bad_map_names_the_key(edit, key: str) -> None:
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in GOOD.items()}
    edit(data)
    with pytest.raises(ConfigError) as info:
        parse_marker_map(data, name="lab", source="lab.yaml", file=Path("lab.yaml"))
    assert f"key '{key}'" in str(info.value) and "lab.yaml" in str(info.value)


def test_marker_named_by_the_map_but_missing_is_reported(tmp_path: Path) -> None:
    """CLI: a map key whose marker the trial lacks -> one line naming file, marker and key; no output."""
    lab = tmp_path / "lab.yaml"
    preset = REPO / "hzd_cli" / "io" / "lab" / "marker_maps" / "fukuchi.yaml"
    lab.write_text(preset.read_text().replace("R.Heel", "R.Calcaneus"))
    out = tmp_path / "s.csv"
    result = CliRunner().invoke(hzd, ["prepare-data", str(WBDS01), "--markers", str(lab), "-o", str(out)])
    assert result.exit_code == 1
    assert "WBDS01walkO01Cmkr.txt" in result.stderr and "'R.Calcaneus' is missing" in result.stderr
    assert "key right.heel" in result.stderr and not out.exists()


def test_plug_in_gait_trial_without_psis_is_refused() -> None:
    with pytest.raises(InputDataError, match="marker 'RASI' is missing.*pelvis.right_asis"):
        body_points(read_marker_trial(WBDS01), load_marker_map("plug-in-gait"))


def _pelvis(width: float = 0.24, depth: float = 0.16) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A pelvis turned 90 deg about the vertical (anterior = lab -Z, right = lab +X), ASIS at 0.9 m."""
    right, left = np.array([[width / 2, 0.9, 0.0]]), np.array([[-width / 2, 0.9, 0.0]])
    return right, left, np.array([[0.0, 0.93, depth]])


def test_pelvis_frame_axes() -> None:
    origin, axes = pelvis_frame(*_pelvis())
    np.testing.assert_allclose(origin, [[0, 0.9, 0]])
    np.testing.assert_allclose(axes[0].T, [[0, 0, -1], [0, 1, 0], [1, 0, 0]], atol=0.2)  # x anterior, y up, z right
    np.testing.assert_allclose(axes[0].T @ axes[0], np.eye(3), atol=1e-12)


def test_harrington_and_bell_values() -> None:
    """Hand-computed from the papers' equations for PW = 240 mm, PD = |(0, 30, 160)| mm."""
    right, left, back = _pelvis()
    depth = np.hypot(30, 160)
    harrington = hip_centres("harrington", right, left, back)
    _, axes = pelvis_frame(right, left, back)
    local = np.linalg.solve(axes[0], 1e3 * (harrington["R"][0] - np.array([0, 0.9, 0])))
    np.testing.assert_allclose(local, [-0.24 * depth - 9.9, -0.30 * 240 - 10.9, 0.33 * 240 + 7.3], atol=1e-9)
    bell = hip_centres("bell", right, left, back)
    local = np.linalg.solve(axes[0], 1e3 * (bell["L"][0] - np.array([0, 0.9, 0])))
    np.testing.assert_allclose(local, [-0.19 * 240, -0.30 * 240, -0.36 * 240], atol=1e-9)


def test_regression_hip_lies_near_the_trochanter_marker() -> None:
    """On WBDS01 Harrington's hip centre is 1-12 cm from the GTR skin marker, medial of it."""
    trial = read_marker_trial(WBDS01)
    harrington = dict(GOOD, pelvis={"right_asis": "R.ASIS", "left_asis": "L.ASIS", "right_psis": "R.PSIS",
                                    "left_psis": "L.PSIS"},
                      right={"knee": "R.Knee", "ankle": "R.Ankle", "heel": "R.Heel", "toe": ["R.MT1", "R.MT5"]},
                      left={"knee": "L.Knee", "ankle": "L.Ankle", "heel": "L.Heel", "toe": ["L.MT1", "L.MT5"]})
    points, _, _ = body_points(trial, parse_marker_map(harrington, name="h", source="test"))
    for side in ("R", "L"):
        distance = np.linalg.norm(points[f"{side}.hip"] - trial.markers[f"{side}.GTR"], axis=1)
        assert 0.01 < np.median(distance) < 0.12
        hip_width = np.linalg.norm(points["R.hip"] - points["L.hip"], axis=1)
        gtr_width = np.linalg.norm(trial.markers["R.GTR"] - trial.markers["L.GTR"], axis=1)
        assert np.all(hip_width < gtr_width)
