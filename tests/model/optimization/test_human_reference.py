"""The human reference at a robot's size: the same Froude number (dynamic similarity)."""

import numpy as np
import pytest

from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.references.human import HumanReference
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"
NAMES = ("p_hip", "m_nsl", "theta_sk", "theta_nsk", "theta_tor")


def _reference(robot: str) -> tuple[HumanReference, HybridSystem]:
    system = HybridSystem(RobotChoice.resolve(robot, SUBJECT).build(), "under")
    return HumanReference.of(read_subject_csv(SUBJECT), NAMES, "cwf", system.robot), system


def test_lengths_scale_by_the_leg_and_time_by_its_square_root():
    """Bolt's legs are about half the subject's: its hip path is s times the human's, its step
    lasts sqrt(s) times as long, and the angles keep their human values."""
    ref, _ = _reference("bolt")
    human = HumanOutputs.of_subject(read_subject_csv(SUBJECT), NAMES)
    s = ref.scale
    assert 0.4 < s < 0.6
    assert np.allclose(ref.data.t, np.sqrt(s) * human.t)
    assert np.allclose(ref.data.y["p_hip"], s * human.y["p_hip"])
    for name in NAMES[1:]:
        assert np.array_equal(ref.data.y[name], human.y[name])
    assert ref.data.weight == human.weight


def test_the_fitted_speed_is_the_humans_at_the_same_froude_number():
    """v / sqrt(g L) is the same for Bolt as for the kneed biped built from the subject (s = 1)."""
    bolt, bolt_system = _reference("bolt")
    kneed, kneed_system = _reference("kneed_biped")
    assert kneed.scale == pytest.approx(1.0)
    v_bolt, v_kneed = bolt.template(bolt_system).v_hip, kneed.template(kneed_system).v_hip
    assert v_bolt / np.sqrt(bolt.scale) == pytest.approx(v_kneed / np.sqrt(kneed.scale), rel=1e-6)
