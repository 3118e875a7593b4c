"""Fixtures every test folder may use: a synthetic subject file, subject 1's PHZD gait (optimized
once per session), its exported trajectories, and one small artifact of each kind for figures.

The session-scoped fixtures only read what they made; the tests write below their own tmp_path.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.subject_csv import write_subject_csv
from hzd_cli.stages.fit import FitConfig, run_fit
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.simulate import SimulateConfig, run_simulate
from hzd_cli.stages.stability import StabilityConfig, run_stability
from tests.support.figures import EXPECTED
from tests.support.paths import REPO
from tests.support.synthetic import synthetic_subject

SUBJECT = REPO / "data" / "subject1.csv"


def pytest_collection_modifyitems(config, items):
    """The slow tests first (otherwise in collection order): `pytest -n 2` hands the first tests out to
    the two workers in turn and the rest to whichever is free, so the long ones are spread over both
    and the many short ones fill the gaps, instead of a long one starting last on one worker."""
    items[:] = sorted(items, key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture
def synthetic_csv(tmp_path: Path) -> Path:
    path = tmp_path / "synthetic.csv"
    write_subject_csv(path, synthetic_subject(noise=0.002))
    return path


@pytest.fixture(scope="session")
def optimized(tmp_path_factory):
    """Subject 1's PHZD gait (one start): the optimize stage's result and its artifact."""
    out = tmp_path_factory.mktemp("opt") / "gait.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, output=out))
    return result, out


@pytest.fixture(scope="session")
def gait(optimized) -> Path:
    """The artifact of :func:`optimized`."""
    return optimized[1]


@pytest.fixture(scope="session")
def exported(gait, tmp_path_factory):
    """``hzd export-trajectory`` of :func:`gait` at 400 Hz in each format: format -> its --json summary."""
    folder = tmp_path_factory.mktemp("traj")
    runner = CliRunner()
    files = {}
    for fmt in ("h5", "csv", "yaml"):
        result = runner.invoke(hzd, ["export-trajectory", str(gait), "--format", fmt, "--rate", "400",
                                     "-o", str(folder / f"traj.{fmt}"), "--json"])
        assert result.exit_code == 0, result.output
        files[fmt] = json.loads(result.output)
    return files


@pytest.fixture(scope="session")
def artifacts(tmp_path_factory, gait) -> dict[str, Path]:
    """One small artifact of each kind, written by the stage functions (the optimize one is :func:`gait`)."""
    d = tmp_path_factory.mktemp("artifacts")
    paths = {kind: d / f"{kind}.h5" for kind in EXPECTED} | {"optimize": gait}
    run_fit(FitConfig(subject=SUBJECT, starts=2, output=paths["fit"]))
    run_simulate(SimulateConfig(gait=paths["optimize"], steps=2, output=paths["simulate"]))
    run_stability(StabilityConfig(gait=paths["optimize"], verify=False, rtol=1e-6, atol=1e-6,
                                  output=paths["stability"]))
    return paths
