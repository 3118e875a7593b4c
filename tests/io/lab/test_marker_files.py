"""Marker trials: Fukuchi .txt and BMClab .trc readers."""

import pytest

from hzd_cli.io.lab.marker_files import read_marker_trial
from tests.support.raw_data import RAW, WALK1, WBDS01


def test_fukuchi_marker_reader_units_and_rate() -> None:
    trial = read_marker_trial(WBDS01)
    assert trial.frames == 374 and trial.rate == 150.0
    assert len(trial.markers) == 22 and trial.markers["R.Heel"].shape == (374, 3)
    assert 0.90 < trial.markers["R.ASIS"][:, 1].min() < trial.markers["R.ASIS"][:, 1].max() < 0.98  # metres
    assert trial.duration == pytest.approx(373 / 150)


def test_trc_reader_drops_empty_virtual_markers() -> None:
    walk1, walk = read_marker_trial(WALK1), read_marker_trial(RAW / "bmclab" / "walk.trc")
    assert (walk1.frames, walk1.rate, len(walk1.markers)) == (364, 150.0, 28)
    assert (walk.frames, len(walk.markers)) == (184, 28)  # 27 declared virtual markers are empty
    assert not any(name.startswith("V_") for name in walk.markers)
    assert 1.00 < walk1.markers["R.ASIS"][:, 1].mean() < 1.05
    assert "Biomecanica2_gait_2020" in walk1.origin and "Teaching" in walk.origin
