"""Force-plate files: Fukuchi *grf.txt and BMClab .forces readers."""

import pytest

from hzd_cli.io.lab.force_files import read_force_trial
from hzd_cli.io.lab.marker_files import read_marker_trial
from tests.support.raw_data import WALK1, WALK1_FORCES, WBDS01, WBDS01_GRF


def test_force_readers() -> None:
    grf = read_force_trial(WBDS01_GRF, read_marker_trial(WBDS01))
    assert grf.rate == 300.0 and grf.vertical.shape == (748, 5)
    assert grf.vertical[:, 0].max() == pytest.approx(846.65, abs=0.01)
    bmc = read_force_trial(WALK1_FORCES, read_marker_trial(WALK1))
    assert bmc.rate == 450.0 and bmc.vertical.shape == (1092, 7) and bmc.plates[-1] == "7"
