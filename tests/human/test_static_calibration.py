"""Static calibration: rigid cluster fits, joint centres carried into walking trials, gaps."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import InputDataError
from hzd_cli.human.body_points import body_points
from hzd_cli.human.clusters import calibrate, rigid_fit
from hzd_cli.human.trials import MarkerTrial
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.marker_map_file import load_marker_map
from hzd_cli.io.subject_csv import read_subject_csv
from tests.support.paths import REPO

RAW = REPO / "data" / "raw"
WBDS01, WBDS01_STATIC = RAW / "fukuchi2018" / "WBDS01walkO01Cmkr.txt", RAW / "fukuchi2018" / "WBDS01static1.txt"
OSIM = RAW / "opensim"
#: The issue's bound on the angles of a cluster trial against its joint-marker twin [rad].
MAX_RMS_RAD = np.radians(2.0)
#: Cluster marker offsets in the segment frame (along the segment from its lower joint,
#: lateral, front), [m]: four markers on a plate on the lateral thigh / shank.
CLUSTER = np.array([[0.22, 0.07, 0.02], [0.14, 0.08, 0.05], [0.14, 0.07, -0.04], [0.09, 0.08, 0.01]])
SEGMENTS = {"TC": ("Knee", "GTR"), "SC": ("Ankle", "Knee")}  # cluster: (origin, far end) markers


def _rotation(angle: float, axis: int) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    i, j = [k for k in range(3) if k != axis]
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


def test_rigid_fit_recovers_a_known_motion_with_a_marker_unseen() -> None:
    rng = np.random.default_rng(1)
    reference = rng.normal(size=(4, 3)) * 0.05
    turns = [_rotation(a, 0) @ _rotation(b, 2) for a, b in rng.uniform(-1.5, 1.5, size=(20, 2))]
    shifts = rng.normal(size=(20, 3))
    observed = np.array([reference @ r.T + d for r, d in zip(turns, shifts)])
    observed[5:9, 2] = np.nan  # one marker unseen: three are enough
    observed[12, :2] = np.nan  # two unseen: no fit
    r, d, rms = rigid_fit(reference, observed)
    good = np.arange(20) != 12
    np.testing.assert_allclose(r[good], np.array(turns)[good], atol=1e-12)
    np.testing.assert_allclose(d[good], shifts[good], atol=1e-12)
    assert np.nanmax(rms) < 1e-12 and np.isnan(r[12]).all()


def _segment_frames(trial: MarkerTrial, side: str, origin: str, far: str) -> np.ndarray:
    """Rotation (N, 3, 3) of a segment: columns along it, lateral (from the ASIS line), front."""
    m = trial.markers
    along = m[f"{side}.{far}"] - m[f"{side}.{origin}"]
    along /= np.linalg.norm(along, axis=1, keepdims=True)
    lateral = (m["R.ASIS"] - m["L.ASIS"]) * (1 if side == "R" else -1)
    lateral -= np.sum(lateral * along, axis=1, keepdims=True) * along
    lateral /= np.linalg.norm(lateral, axis=1, keepdims=True)
    return np.stack([along, lateral, np.cross(along, lateral)], axis=2)


def _with_clusters(trial: MarkerTrial, rng: np.random.Generator, artefact_m: float, noise_m: float,
                   tilt: float = 0.0, drop_joints: bool = True) -> dict[str, np.ndarray]:
    """Markers plus rigid 4-marker thigh/shank clusters (soft-tissue artefact: a 1.1 s sinusoid of
    ``artefact_m`` along a random direction per marker, plus white noise), joint markers dropped."""
    markers = dict(trial.markers)
    for side in ("R", "L"):
        for cluster, (origin, far) in SEGMENTS.items():
            frames = _segment_frames(trial, side, origin, far) @ _rotation(tilt, 1)  # about the lateral axis
            for k, offset in enumerate(CLUSTER):
                direction = rng.normal(size=3)
                wobble = artefact_m * np.sin(2 * np.pi * trial.time / 1.1 + rng.uniform(0, 6.3))[:, None]
                position = trial.markers[f"{side}.{origin}"] + frames @ offset
                markers[f"{side}.{cluster}{k + 1}"] = (position + wobble * direction / np.linalg.norm(direction)
                                                       + rng.normal(scale=noise_m, size=position.shape))
    if drop_joints:
        for side in ("R", "L"):
            for joint in ("GTR", "Knee", "Ankle"):
                markers.pop(f"{side}.{joint}")
    return markers


def _write(path: Path, trial: MarkerTrial, markers: dict[str, np.ndarray]) -> Path:
    """A Fukuchi-style .txt file (mm, times to the ms)."""
    names = list(markers)
    header = "\t".join(["Time"] + [f"{n}{a}" for n in names for a in "XYZ"])
    data = np.column_stack([np.round(trial.time, 3)] + [markers[n] * 1000 for n in names])
    np.savetxt(path, data, delimiter="\t", header=header, comments="", fmt="%.6f")
    return path


def _cluster_map(path: Path) -> Path:
    data = yaml.safe_load((REPO / "hzd_cli" / "io" / "lab" / "marker_maps" /
                           "fukuchi.yaml").read_text())
    for side, key in (("R", "right"), ("L", "left")):
        data[key]["thigh_cluster"] = [f"{side}.TC{k}" for k in range(1, 5)]
        data[key]["shank_cluster"] = [f"{side}.SC{k}" for k in range(1, 5)]
    path.write_text(yaml.safe_dump(data))
    return path


def run(*args: object):
    return CliRunner().invoke(hzd, ["prepare-data"] + [str(a) for a in args])


def _rms(a: Path, b: Path) -> dict[str, float]:
    sa, sb = read_subject_csv(a), read_subject_csv(b)
    return {k: float(np.sqrt(np.mean((sa.angles[k] - sb.angles[k]) ** 2))) for k in sa.angles}


@pytest.fixture(scope="module")
def cluster_case(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """WBDS01 as joint markers (the reference), and as clusters plus the real static trial."""
    d = tmp_path_factory.mktemp("clusters")
    rng = np.random.default_rng(7)
    walk, static = read_marker_trial(WBDS01), read_marker_trial(WBDS01_STATIC)
    files = {"walk": _write(d / "WBDS01walkO01Cmkr.txt", walk, _with_clusters(walk, rng, 0.004, 0.0005)),
             "static": _write(d / "WBDS01static1.txt", static,
                              _with_clusters(static, rng, 0.0, 0.0005, drop_joints=False)),
             "tilted": _write(d / "tilted.txt", static,
                              _with_clusters(static, rng, 0.0, 0.0005, tilt=np.radians(8), drop_joints=False)),
             "map": _cluster_map(d / "clusters.yaml"), "reference": d / "reference.csv"}
    assert run(WBDS01, "-o", files["reference"]).exit_code == 0
    return files


def test_clusters_and_static_trial_match_the_joint_markers(cluster_case: dict[str, Path], tmp_path: Path) -> None:
    out = tmp_path / "clusters.csv"
    result = run(cluster_case["walk"], "--markers", cluster_case["map"], "--static", cluster_case["static"], "-o", out)
    assert result.exit_code == 0, result.output
    rms = _rms(out, cluster_case["reference"])
    assert max(rms.values()) < MAX_RMS_RAD, {k: np.degrees(v) for k, v in rms.items()}
    assert read_subject_csv(out).metadata["static_trial"] == "WBDS01static1.txt"


def test_a_wrong_static_calibration_is_detected(cluster_case: dict[str, Path], tmp_path: Path) -> None:
    """Negative control: clusters mounted 8 deg differently in the static trial -> angles off by more than 2 deg."""
    out = tmp_path / "tilted.csv"
    assert run(cluster_case["walk"], "--markers", cluster_case["map"], "--static", cluster_case["tilted"],
               "-o", out).exit_code == 0
    assert max(_rms(out, cluster_case["reference"]).values()) > MAX_RMS_RAD


def test_cluster_trial_without_static_names_the_joint_marker(cluster_case: dict[str, Path], tmp_path: Path) -> None:
    result = run(cluster_case["walk"], "--markers", cluster_case["map"], "-o", tmp_path / "x.csv")
    assert result.exit_code == 1 and "marker 'R.GTR' is missing" in result.stderr and "--static" in result.stderr


def test_static_trial_without_cluster_markers(tmp_path: Path) -> None:
    result = run(OSIM / "subject01_walk1.trc", "--markers", "opensim-gait", "--static", WBDS01_STATIC,
                 "-o", tmp_path / "x.csv")
    assert result.exit_code == 1
    assert "WBDS01static1.txt" in result.stderr and "no marker 'R.Thigh.Upper'" in result.stderr
    assert "right.thigh_cluster" in result.stderr and not (tmp_path / "x.csv").exists()


def test_gaps_filled_from_the_cluster_or_interpolated_or_refused(cluster_case: dict[str, Path]) -> None:
    walk = read_marker_trial(cluster_case["walk"])
    marker_map = load_marker_map(cluster_case["map"])
    calibration = calibrate(read_marker_trial(cluster_case["static"]), marker_map)
    full, _, _ = body_points(walk, marker_map, calibration)
    walk.markers["R.TC2"][100:140] = np.nan  # 40 frames: filled from the three other thigh markers
    walk.markers["L.Heel"][200:206] = np.nan  # 6 frames: interpolated
    points, cut, report = body_points(walk, marker_map, calibration, max_gap_s=0.1)
    assert report.from_cluster == {"R.TC2": 40} and report.interpolated == {"L.Heel": 6}
    np.testing.assert_allclose(points["R.knee"], full["R.knee"], atol=5e-3)  # within the 4 mm artefact
    np.testing.assert_allclose(points["L.heel"][200:206], full["L.heel"][200:206], atol=2e-3)
    walk.markers["L.Heel"][200:230] = np.nan
    with pytest.raises(InputDataError, match=r"'L.Heel' is not seen in frames 200-229 .* 30 frames; at most 15"):
        body_points(walk, marker_map, calibration, max_gap_s=0.1)


def test_filled_frames_are_reported(cluster_case: dict[str, Path], tmp_path: Path) -> None:
    """The number of frames filled per marker is printed, in the --json summary and in the subject file."""
    walk = read_marker_trial(cluster_case["walk"])
    walk.markers["R.TC2"][100:140] = np.nan
    walk.markers["L.Heel"][200:206] = np.nan
    gappy = _write(tmp_path / "WBDS01walkO01Cmkr.txt", walk, walk.markers)
    gappy.write_text(gappy.read_text().replace("\tnan", "\t"))  # gaps are empty cells
    args = (gappy, "--markers", cluster_case["map"], "--static", cluster_case["static"])
    result = run(*args, "-o", tmp_path / "s.csv")
    assert result.exit_code == 0, result.output
    assert ("gaps, WBDS01walkO01Cmkr.txt: 0 + 0 frames cut at the ends; filled: from clusters R.TC2 40 frames; "
            "interpolated L.Heel 6 frames") in result.stdout
    expected = {"WBDS01walkO01Cmkr.txt": {"trimmed_frames": [0, 0], "filled_from_cluster": {"R.TC2": 40},
                                          "interpolated": {"L.Heel": 6}}}
    assert read_subject_csv(tmp_path / "s.csv").metadata["gaps"] == expected
    summary = run(*args, "-o", tmp_path / "j.csv", "--json")
    assert json.loads(summary.stdout)["gaps"] == expected


def test_unseen_ends_are_cut(tmp_path: Path) -> None:
    walk = read_marker_trial(WBDS01)
    walk.markers["R.Heel"][:12] = np.nan
    walk.markers["L.MT5"][-5:] = np.nan
    points, cut, report = body_points(walk, load_marker_map("fukuchi"))
    assert (report.trimmed_start, report.trimmed_end) == (12, 5) and cut.frames == walk.frames - 17
    assert cut.start == pytest.approx(12 / 150) and points["R.heel"].shape == (walk.frames - 17, 3)


def test_real_clusters_agree_with_opensim_inverse_kinematics() -> None:
    """OpenSim's example trial: thigh/shank clusters + static trial, against OpenSim's own IK of
    the same trial (gait2354 model, 0.4-1.6 s): the segment pitches correlate above 0.99 and,
    apart from constant offsets of a few degrees (the model's segment axes are not the lines
    between our joint centres), differ by 1.1-2.4 deg RMS."""
    from hzd_cli.human.filtering import lowpass
    from hzd_cli.io.lab.opensim_file import read_opensim_table
    from hzd_cli.human.sagittal import to_sagittal
    from hzd_cli.human.segment_angles import segment_pitches
    from hzd_cli.human.treadmill import treadmill_direction

    marker_map = load_marker_map("opensim-gait")
    calibration = calibrate(read_marker_trial(OSIM / "subject01_static.trc"), marker_map)
    raw, _, _ = body_points(read_marker_trial(OSIM / "subject01_walk1.trc"), marker_map, calibration)
    points = {k: lowpass(v, 60.0, 6.0) for k, v in raw.items()}
    direction = treadmill_direction(points)
    pitches = segment_pitches({k: to_sagittal(v, direction) for k, v in points.items()})
    ik = read_opensim_table(OSIM / "subject01_walk1_ik.mot").columns
    frames = np.round(ik["time"] * 60).astype(int)
    for side, s in (("R", "r"), ("L", "l")):
        thigh = np.radians(ik["pelvis_tilt"] + ik[f"hip_flexion_{s}"])
        knee = -np.radians(ik[f"knee_angle_{s}"])
        for ours, theirs in ((pitches[f"{side}.thigh"][frames], thigh),
                             ((pitches[f"{side}.thigh"] - pitches[f"{side}.shank"])[frames], knee)):
            assert np.corrcoef(ours, theirs)[0, 1] > 0.99
            assert np.std(ours - theirs) < np.radians(3.0)
