"""hzd prepare-data as a user calls it: raw trials with plates to a subject file, pooled trials,
bad input, YAML configuration, help."""

from __future__ import annotations

import json
from pathlib import Path

import h5py
import pytest

from hzd_cli.io.subject_csv import read_subject_csv
from tests.support.raw_data import (
    STATIC,
    WALK1,
    WALK1_FORCES,
    WALK2,
    WALK2_FORCES,
    WBDS01,
    WBDS01_GRF,
    run,
)


def test_cli_end_to_end_with_plates(tmp_path: Path) -> None:
    out = tmp_path / "subject1.csv"
    result = run(WBDS01, "--forces", WBDS01_GRF, "-o", out, "--json")
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["steps_averaged"] == 3 and summary["plate_agreement"]["pairs"] == 3
    subject = read_subject_csv(out)
    a = subject.angles
    assert len(subject.t) == 101 and subject.t[-1] == pytest.approx(subject.metadata["step_duration_s"], abs=1e-3)
    assert a["theta_sf"][0] > 0 and a["theta_hip"][0] > 0 and a["theta_sf"][-1] < 0 and a["theta_hip"][-1] < 0
    assert a["theta_sk"].min() > -0.1 and a["theta_nsk"].min() > -0.1
    meta = subject.metadata
    assert meta["height_source"] == "estimated" and meta["mass_source"] == "nominal" and meta["mass_kg"] == 70.0
    assert 0.35 < meta["thigh_length_m"] < 0.5 and 1.1 < meta["walking_speed_m_s"] < 1.4
    events = meta["events"]
    flat, lift = events["stance_foot_flat"]["mean_s"], events["stance_heel_lift"]["mean_s"]
    assert 0 < events["swing_toe_off"]["mean_s"] < lift and 0 < flat < lift < meta["step_duration_s"]
    assert "WBDS01walkO01Cmkr.txt" in meta["source"] and "CC BY 4.0" in meta["licence"]
    with h5py.File(tmp_path / "subject1.prepare-data.h5") as h5:
        assert h5.attrs["hzd_kind"] == "prepare-data"
        assert h5["steps/theta_sf"].shape == (3, 101) and h5["walking_direction"].shape == (1, 3)
        assert set(h5["heel_strikes/source"].asstr()[()]) == {"markers", "forces"}


def test_pooled_trials_and_plate_heel_strikes(tmp_path: Path) -> None:
    out = tmp_path / "s.csv"
    result = run(WALK1, WALK2, "--forces", WALK1_FORCES, "--forces", WALK2_FORCES, "--heel-strike", "forces",
                 "--mass", "62", "--height", "1.7", "--artifact", tmp_path / "x.h5", "-o", out)
    assert result.exit_code == 0, result.output
    meta = read_subject_csv(out).metadata
    assert meta["steps_averaged"] == 6 and {s["trial"] for s in meta["steps"]} == {"walk1.trc", "walk2.trc"}
    assert (meta["mass_source"], meta["height_source"], meta["height_m"]) == ("measured", "measured", 1.7)
    assert meta["heel_strike_method"].startswith("forces") and (tmp_path / "x.h5").is_file()


def _edit(source: Path, target: Path, change) -> Path:
    lines = source.read_text().splitlines()
    target.write_text("\n".join(change(lines)) + "\n")
    return target


def _drop_column(lines: list[str], name: str) -> list[str]:
    j = lines[0].split("\t").index(name)
    return ["\t".join(f for k, f in enumerate(line.split("\t")) if k != j) for line in lines]


def _set_cell(lines: list[str], row: int, column: str, value: str) -> list[str]:
    j = lines[0].split("\t").index(column)
    fields = lines[row - 1].split("\t")
    fields[j] = value
    return lines[:row - 1] + ["\t".join(fields)] + lines[row:]


BAD_INPUTS = {
    "empty": (lambda d: _edit(WBDS01, d / "emptymkr.txt", lambda lines: []), ["the file is empty"]),
    "missing column": (lambda d: _edit(WBDS01, d / "colmkr.txt", lambda lines: _drop_column(lines, "R.HeelZ")),
                       ["line 1", "R.HeelX", "R.HeelY"]),
    "non-numeric": (lambda d: _edit(WBDS01, d / "nanmkr.txt",
                                    lambda lines: _set_cell(lines, 57, "L.KneeY", "4x7")),
                    ["line 57", "column 'L.KneeY'", "'4x7' is not a number"]),
    "few frames": (lambda d: _edit(WBDS01, d / "shortmkr.txt", lambda lines: lines[:9]),
                   ["only 8 frames", "no heel strike", "heel strike"]),
    "standing": (lambda d: STATIC, ["WBDS01static1.txt", "no detectable heel strike"]),
    "missing file": (lambda d: d / "nothere.txt", ["nothere.txt", "no such file"]),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_is_reported_and_nothing_written(tmp_path: Path, case: str) -> None:
    make, expected = BAD_INPUTS[case]
    raw = make(tmp_path)
    out = tmp_path / "out" / "subject.csv"
    result = run(raw, "-o", out)
    assert result.exit_code != 0
    message = result.stderr
    assert message.startswith("error: ") and str(raw.name) in message
    for text in expected:
        assert text in message, message
    assert not out.exists() and not (tmp_path / "out" / "subject.prepare-data.h5").exists()


def test_unknown_yaml_key_is_reported(tmp_path: Path) -> None:
    config = tmp_path / "prep.yaml"
    config.write_text("prepare-data:\n  cutof-hz: 5\n")
    out = tmp_path / "subject.csv"
    result = run(WBDS01, "-o", out, "--config", config)
    assert result.exit_code == 2
    assert "prep.yaml" in result.stderr and "cutof-hz" in result.stderr and "cutoff-hz" in result.stderr
    assert not out.exists() and not (tmp_path / "subject.prepare-data.h5").exists()


def test_yaml_config_gives_the_options(tmp_path: Path) -> None:
    out = tmp_path / "s.csv"
    config = tmp_path / "prep.yaml"
    config.write_text(f"prepare-data:\n  raw: [{WBDS01}]\n  output: {out}\n  samples: 51\n  mass: 80\n")
    result = run("--config", config, "--samples", "41")  # the flag wins over the file
    assert result.exit_code == 0, result.output
    subject = read_subject_csv(out)
    assert len(subject.t) == 41 and subject.metadata["mass_kg"] == 80.0
    with h5py.File(tmp_path / "s.prepare-data.h5") as h5:
        assert "samples: 41" in h5.attrs["config_yaml"] and "trial1" in h5.attrs["inputs_json"]


def test_help_explains_every_option() -> None:
    text = run("--help").stdout
    for option in ("--output", "--forces", "--heel-strike", "--subject-name", "--mass", "--height", "--source",
                   "--licence", "--artifact", "--cutoff-hz", "--samples", "--force-threshold", "--toe-clearance",
                   "--foot-rate-threshold", "--config", "--json"):
        assert option in text
