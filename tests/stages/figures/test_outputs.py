"""Output figures: the standard-deviation band of the human data."""

from hzd_cli.stages.figures.outputs import SD_LABEL, angle_sd
from tests.support.synthetic import synthetic_subject


def test_sd_band_only_for_joint_angle_outputs():
    subject = synthetic_subject()
    sd = angle_sd(subject, ["p_hip", "m_nsl", "theta_hip", "theta_sk", "theta_nsk"])
    assert set(sd) == {"theta_hip", "theta_sk", "theta_nsk"}
    assert "joint-angle outputs only" in SD_LABEL
