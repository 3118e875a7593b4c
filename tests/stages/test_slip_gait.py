"""The slip stage on ATRIAS's parameters: a stable gait and its artifact."""

import pytest

from hzd_cli.io.artifact import read_artifact, read_strings
from hzd_cli.model.slip.domains import DOUBLE
from hzd_cli.stages.slip_gait import SlipConfig, run_slip


def test_atrias_like_gait_is_stable(tmp_path):
    result = run_slip(SlipConfig(output=tmp_path / "slip.h5"))
    g = result.gait
    assert g.model.mass == pytest.approx(58.1876) and g.model.rest_length == 0.9
    assert g.model.stiffness == pytest.approx(2 * 4118.3 / (1 - 0.81), abs=0.1)
    assert g.stable and g.spectral_radius < 0.9 and g.speed == pytest.approx(0.9, abs=1e-8)
    assert abs(result.check.growth - g.spectral_radius) < 1e-3
    with read_artifact(tmp_path / "slip.h5", "slip") as h5:
        assert bool(h5.attrs["stable"]) and h5["jacobian"].shape == (2, 2)
        assert read_strings(h5["trajectory/phase"])[0] == DOUBLE
