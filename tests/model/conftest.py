"""Fixtures of the model's tests: the kneed biped of Ames 2011 (subject 1, Winter's mass placement)."""

import pytest

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot


@pytest.fixture(scope="module")
def biped():
    return load_robot("kneed_biped", published_parameters("ames_s1", "winter"))
