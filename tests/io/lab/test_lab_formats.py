"""Lab formats: C3D (ezc3d), TRC of any marker set, OpenSim GRF and IK .mot files."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import InputDataError
from hzd_cli.human.opensim_angles import virtual_marker_trial
from hzd_cli.io.lab.c3d_file import read_c3d_forces, read_c3d_markers, write_c3d
from hzd_cli.io.lab.force_files import read_force_trial
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.opensim_file import read_grf, read_opensim_table
from hzd_cli.io.subject_csv import read_subject_csv
from tests.support.paths import REPO

RAW = REPO / "data" / "raw"
WBDS01, WBDS01_GRF = RAW / "fukuchi2018" / "WBDS01walkO01Cmkr.txt", RAW / "fukuchi2018" / "WBDS01walkO01Cgrf.txt"
C3D, C3D_MAP = RAW / "c3d" / "WBDS01walkO01C.c3d", RAW / "c3d" / "wbds-pig.yaml"
OSIM = RAW / "opensim"
WALK, STATIC = OSIM / "subject01_walk1.trc", OSIM / "subject01_static.trc"
GRF, IK = OSIM / "subject01_walk1_grf.mot", OSIM / "subject01_walk1_ik.mot"
#: float32 positions in mm carry about 6e-8 relative error; the angles agree to this [rad].
FLOAT32_TOLERANCE_RAD = 1e-5


def run(*args: object):
    """``hzd prepare-data ARGS`` in-process."""
    return CliRunner().invoke(hzd, ["prepare-data"] + [str(a) for a in args])


# ---------------------------------------------------------------- C3D

def test_c3d_reader_units_rate_and_vertical_axis() -> None:
    """The shipped C3D is WBDS01 stored Z up in mm as float32: read back Y up in metres."""
    c3d, txt = read_c3d_markers(C3D), read_marker_trial(WBDS01)
    assert (c3d.rate, c3d.frames, len(c3d.markers)) == (150.0, 374, 22)
    np.testing.assert_allclose(c3d.markers["RKNE"], txt.markers["R.Knee"], atol=2e-7)
    assert 0.90 < c3d.markers["RASI"][:, 1].min()  # lab Y is up again
    forces = read_c3d_forces(C3D)
    grf = read_force_trial(WBDS01_GRF, txt)
    assert forces.rate == 300.0 and forces.vertical.shape == (748, 5)
    np.testing.assert_allclose(forces.vertical, grf.vertical, atol=1e-3)


def test_c3d_subject_equals_the_text_trial_to_float32(tmp_path: Path) -> None:
    """Renamed markers, C3D storage and analog plates change nothing but float32 rounding."""
    results = {}
    for name, args in (("txt", [WBDS01, "--forces", WBDS01_GRF]), ("c3d", [C3D, "--markers", C3D_MAP])):
        result = run(*args, "-o", tmp_path / f"{name}.csv", "--json")
        assert result.exit_code == 0, result.output
        results[name] = json.loads(result.stdout)
    a, b = read_subject_csv(tmp_path / "txt.csv"), read_subject_csv(tmp_path / "c3d.csv")
    for column in a.angles:
        np.testing.assert_allclose(b.angles[column], a.angles[column], atol=FLOAT32_TOLERANCE_RAD, err_msg=column)
    assert results["c3d"]["plate_agreement"] == results["txt"]["plate_agreement"]  # C3D plates found by themselves
    assert b.metadata["steps_averaged"] == 3 and b.metadata["thigh_length_m"] == a.metadata["thigh_length_m"]


def _write_small(path: Path, units: str = "mm", labels: list[str] | None = None) -> Path:
    trial = read_marker_trial(WBDS01)
    markers = dict(list(trial.markers.items())[:4])
    write_c3d(path, trial.rate, markers)
    if units != "mm" or labels:
        import ezc3d

        c3d = ezc3d.c3d(str(path))
        c3d["parameters"]["POINT"]["UNITS"]["value"] = [units]
        if labels:
            c3d["parameters"]["POINT"]["LABELS"]["value"] = labels
        c3d.write(str(path))
    return path


def test_readme_tour_c3d_example_prints_what_it_shows(tmp_path: Path) -> None:
    """The README's C3D example, run with its output moved to tmp_path, prints the lines the README shows."""
    import shlex

    block = (REPO / "README.md").read_text().split("$ hzd prepare-data data/raw/c3d/", 1)[1].split("```", 1)[0]
    command, *shown = block.splitlines()
    args = [str(REPO / a) if (REPO / a).is_file() else a for a in shlex.split("data/raw/c3d/" + command)]
    out = args.index("-o") + 1
    args[out] = str(tmp_path / Path(args[out]).name)
    result = run(*args)
    assert result.exit_code == 0, result.output
    shown = [line for line in shown if line and line != "..."]
    assert len(shown) >= 3 and shown == [line for line in result.stdout.splitlines() if line in shown], result.stdout


def test_c3d_unit_that_is_not_a_length(tmp_path: Path) -> None:
    with pytest.raises(InputDataError, match="POINT:UNITS is 'deg', not a length") as info:
        read_c3d_markers(_write_small(tmp_path / "deg.c3d", units="deg"))
    assert "deg.c3d" in str(info.value)
    metres = read_c3d_markers(_write_small(tmp_path / "m.c3d", units="m"))
    assert metres.markers["R.ASIS"][:, 1].min() > 900  # taken at its word: 1000 times too large


def test_c3d_repeated_label_without_descriptions(tmp_path: Path) -> None:
    path = _write_small(tmp_path / "dup.c3d", labels=["RKNE", "RKNE", "LKNE", "LANK"])
    with pytest.raises(InputDataError, match="the label 'RKNE' names 2 points"):
        read_c3d_markers(path)


def test_not_a_c3d_file(tmp_path: Path) -> None:
    fake = tmp_path / "walk.c3d"
    fake.write_bytes(b"\x00" * 600)
    with pytest.raises(InputDataError, match="walk.c3d"):
        read_c3d_markers(fake)


# ---------------------------------------------------------------- OpenSim

def test_opensim_trc_of_its_own_marker_set() -> None:
    walk, static = read_marker_trial(WALK), read_marker_trial(STATIC)
    assert (walk.rate, walk.frames, len(walk.markers)) == (60.0, 151, 41)
    assert "R.Thigh.Front" in walk.markers and "R.Knee.Lat" not in walk.markers
    assert "R.Knee.Med" in static.markers and static.frames == 300


def test_opensim_grf_and_ik_tables() -> None:
    grf = read_grf(GRF)
    assert grf.rate == 600.0 and grf.plates == ["ground", "1_ground"] and grf.vertical.shape == (1501, 2)
    assert 700 < grf.vertical[:, 0].max() < 1000
    ik = read_opensim_table(IK)
    assert ik.in_degrees is True and ik.columns["time"][0] == pytest.approx(0.4)
    trial, _ = virtual_marker_trial(ik, 0.45, 0.43)
    assert trial.rate == 60.0 and trial.start == pytest.approx(0.4) and trial.frames == 73
    thigh = np.linalg.norm(trial.markers["R.knee"] - trial.markers["R.hip"], axis=1)
    np.testing.assert_allclose(thigh, 0.45)


def test_ik_angles_come_back_through_the_virtual_markers() -> None:
    """Planar forward kinematics then segment pitches return OpenSim's angles exactly (no filter)."""
    from hzd_cli.human.body_points import body_points
    from hzd_cli.human.sagittal import to_sagittal
    from hzd_cli.human.segment_angles import segment_pitches

    ik = read_opensim_table(IK)
    trial, virtual = virtual_marker_trial(ik, 0.45, 0.43)
    points, _, _ = body_points(trial, virtual)
    pitches = segment_pitches({k: to_sagittal(v, np.array([1.0, 0, 0])) for k, v in points.items()})
    deg = np.pi / 180
    thigh = (ik.columns["pelvis_tilt"] + ik.columns["hip_flexion_l"]) * deg
    np.testing.assert_allclose(pitches["L.thigh"], thigh, atol=1e-12)
    np.testing.assert_allclose(pitches["L.thigh"] - pitches["L.shank"], -ik.columns["knee_angle_l"] * deg, atol=1e-12)
    np.testing.assert_allclose(pitches["pelvis"], ik.columns["pelvis_tilt"] * deg, atol=1e-12)


def test_angles_path_end_to_end(tmp_path: Path) -> None:
    """IK angles + GRF: heel strikes from the GRF, lengths from the flags, treadmill speed from the feet."""
    out = tmp_path / "ik.csv"
    result = run(IK, "--angles", "opensim", "--forces", GRF, "--heel-strike", "forces", "--thigh-length", "0.44",
                 "--calf-length", "0.43", "-o", out)
    assert result.exit_code == 0, result.output
    subject = read_subject_csv(out)
    meta = subject.metadata
    assert (meta["thigh_length_m"], meta["calf_length_m"]) == (0.44, 0.43)
    assert meta["steps_averaged"] == 1 and meta["treadmill_trials"] == ["subject01_walk1_ik.mot"]
    # the GRF's right strike at 0.6183 s is 0.2183 s after the IK file's first frame (0.4 s)
    assert meta["steps"][0]["heel_strike_s"] == pytest.approx(0.6183 - 0.4, abs=2e-3)
    assert 1.0 < meta["walking_speed_m_s"] < 1.5 and "OpenSim IK" in meta["marker_set"]
    assert subject.angles["theta_sk"].max() > 0.25 and subject.angles["theta_nsk"].max() > 0.9  # flexion positive


def test_angles_need_segment_lengths(tmp_path: Path) -> None:
    result = run(IK, "--angles", "opensim", "-o", tmp_path / "x.csv")
    assert result.exit_code == 2 and "segment lengths" in result.stderr and not (tmp_path / "x.csv").exists()


@pytest.mark.parametrize("trial, static", [(IK, None), (GRF, None), (WALK, IK)])
def test_mot_file_as_a_marker_trial_says_what_it_needs(tmp_path: Path, trial: Path, static: Path | None) -> None:
    """An IK or GRF .mot given as a marker trial (no --angles) or as the static trial is one error naming it."""
    extra = ["--markers", "opensim-gait", "--static", static] if static else []
    result = run(trial, *extra, "-o", tmp_path / "out" / "s.csv")
    named = static or trial
    assert result.exit_code == 1 and result.stderr.startswith(f"error: {named}: an OpenSim .mot/.sto file")
    assert "--angles opensim" in result.stderr and "--forces" in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()


def test_force_file_that_does_not_cover_the_trial(tmp_path: Path) -> None:
    lines = GRF.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    short = tmp_path / "subject01_walk1_grf.mot"
    short.write_text("\n".join(lines[:end + 2 + 600]) + "\n")  # 1.0 s of a 2.5 s trial
    result = run(WALK, "--markers", "opensim-gait", "--static", STATIC, "--forces", short, "-o", tmp_path / "s.csv")
    assert result.exit_code == 1 and "subject01_walk1_grf.mot" in result.stderr and "covers 0.000-0.998 s" in result.stderr
    assert not (tmp_path / "s.csv").exists()
