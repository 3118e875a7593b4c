"""The transcription's settings: the back-off of a margin a simulated design broke."""

from __future__ import annotations

import pytest

from hzd_cli.model.optimization.collocation.settings import BACK_OFF, TranscriptionSettings


@pytest.mark.parametrize("reason, name, before, after", [
    ("friction", "friction_margin", 0.0, 0.03),
    ("normal_force", "force_margin", 0.005, 0.02),
    ("impulse", "impulse_tolerance", 1e-3, 5e-4),      # a tolerance: narrowed, not widened
    ("lift_off", "lift_speed", 0.02, 0.04),
])
def test_a_back_off_widens_the_broken_rows_margin_once_and_nothing_else(reason, name, before, after):
    plain = TranscriptionSettings()
    wider = plain.backed_off(reason)
    assert (getattr(plain, name), getattr(wider, name)) == (before, after)
    assert {k: v for k, v in vars(wider).items() if k != name} == {k: v for k, v in vars(plain).items() if k != name}
    assert wider.backed_off(reason) is None                  # as wide already: no second back-off


def test_a_reason_without_a_margin_has_no_back_off():
    assert set(BACK_OFF) == {"friction", "normal_force", "impulse", "lift_off"}
    for reason in ("scuff", "foot_below_ground", "guard_not_reached", "integration", None):
        assert TranscriptionSettings().backed_off(reason) is None
