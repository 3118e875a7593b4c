"""Every hzd error crosses a process boundary (a forked search, a Dask worker) as it was raised."""

import pickle

import pytest

from hzd_cli.errors import (
    ArtifactError,
    ConfigError,
    EngineError,
    HzdError,
    InfeasibleError,
    InputDataError,
    RobotModelError,
    SimulationError,
    SingularDecouplingError,
)

ERRORS = [
    HzdError("plain", hint="a hint"),
    ConfigError("must be positive", file="run.yaml", key="simulate.steps", hint="give 10"),
    InputDataError("not a number", file="subject.csv", row=3, column="knee"),
    ArtifactError("not an artifact", file="x.h5"),
    RobotModelError("no such joint", file="robot.yaml", name="knee"),
    SingularDecouplingError("single_support", 1e12),
    InfeasibleError("not solved", domain="pre_impact", residuals={"RC3": 1e-3}, hint="refine"),
    SimulationError("the foot slips", step=4, time=2.5, domain="post_impact", reason="friction", hint="slower"),
    EngineError("no OpenGL", engine="mujoco"),
]


@pytest.mark.parametrize("error", ERRORS, ids=lambda e: type(e).__name__)
def test_an_error_pickles_with_its_message_and_attributes(error):
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is type(error) and str(again) == str(error) and again.args == error.args
    assert vars(again) == vars(error)
