"""Marker-map files: the shipped presets, the default map, unknown presets and bad YAML."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hzd_cli.errors import ConfigError
from hzd_cli.io.lab import marker_set
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.marker_map_file import load_marker_map, preset_names
from tests.support.paths import REPO

WBDS01 = REPO / "data" / "raw" / "fukuchi2018" / "WBDS01walkO01Cmkr.txt"


def test_presets_load_and_name_their_markers() -> None:
    assert {"fukuchi", "bmclab", "plug-in-gait", "opensim-gait", "helen-hayes"} <= set(preset_names())
    pig = load_marker_map("plug-in-gait")
    assert pig.hip_centre == "harrington" and pig.legs["L"].knee == ("LKNE",) and pig.pelvis["left_psis"] == "LPSI"
    opensim = load_marker_map("opensim-gait")
    assert opensim.legs["R"].knee == ("R.Knee.Lat", "R.Knee.Med") and len(opensim.legs["L"].shank_cluster) == 3
    assert opensim.key_of("L.Shank.Rear") == "left.shank_cluster" and opensim.key_of("V.Sacral") == "pelvis.sacrum"


def test_default_map_reproduces_the_fixed_marker_set() -> None:
    """The fukuchi preset gives the very points the stage has always used (GTR, Knee, ...)."""
    trial = read_marker_trial(WBDS01)
    points = marker_set.body_points(trial)
    np.testing.assert_array_equal(points["R.hip"], trial.markers["R.GTR"])
    np.testing.assert_array_equal(points["L.toe"], np.mean([trial.markers["L.MT1"], trial.markers["L.MT5"]], axis=0))
    np.testing.assert_array_equal(points["pelvis"], np.mean([trial.markers[m] for m in
                                                             ("R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS")], axis=0))


def test_unknown_preset_or_file_is_a_config_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="neither a marker-map file nor a preset"):
        load_marker_map("vicon-full-body")
    bad = tmp_path / "bad.yaml"
    bad.write_text("pelvis: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_marker_map(bad)
