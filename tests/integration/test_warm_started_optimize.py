"""Multi-domain gaits from optimize (warm-started) to simulate: AMBER2 on the mean subject from its
robot YAML's design, ATRIAS on its SLIP reference from its shipped gait.

AMBER2's is the optimize of `hzd run configs/zhao2016_amber2.yaml` (the same options), so its
test reads that one run (the session fixture ``amber2_run`` of tests/integration/conftest.py, shared
with tests/integration/test_run.py) instead of optimizing again."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.gait_file import load_gait
from hzd_cli.model.optimization import slip_inspired as so
from hzd_cli.io.robot_library import ROBOTS_DIR
from tests.support.amber2 import AMBER2_RUN, AMBER2_RUN_STEPS
from tests.support.hzd_run import stage_summary
from tests.support.paths import REPO

#: Every test here takes more than 10 s (docs/testing.md).
pytestmark = pytest.mark.slow

SHIPPED = REPO / "robots" / "atrias" / "gait_slip_eps100.yaml"
#: The gait closest to the SLIP, stable at eps 20-60 only (docs/multi_domain.md).
CLOSER = REPO / "robots" / "atrias" / "gait_slip.yaml"
DESIGN = ROBOTS_DIR / "amber2" / "design_subject_mean.yaml"


@pytest.mark.xdist_group(AMBER2_RUN)
def test_amber2_from_its_design_writes_an_artifact_simulate_reads(amber2_run):
    """AMBER2 from the robot YAML's design of the mean subject: a design within 5 % of that one's cost
    (6.2886; from it the solve is well-conditioned, docs/limits.md) that meets its rows and passes the
    check (the simulated step is the designed one, stable), an artifact with the human data and a
    pre-impact configuration near the design's, which simulate walks."""
    folder, run = amber2_run
    out = folder / "optimize-phzd.h5"
    summary = stage_summary(run, "optimize-phzd")
    assert summary["method"] == "collocation" and abs(summary["cost"] / 6.2886 - 1.0) < 0.05
    assert summary["max_violation"] < 1e-6 and summary["step_difference"] < 5e-3 and summary["max_eigenvalue"] < 1
    spec = load_gait(out)
    assert spec.actuation == "multi_domain" and spec.initial_state.shape == (18,) and spec.epsilon == 20
    assert np.max(np.abs(spec.initial_state[:9] - load_gait(DESIGN).initial_state[:9])) < 0.05   # q: the same step
    with h5py.File(out) as h5:
        assert h5["human/theta_sk/data"].shape == h5["human/t"].shape
    walked = stage_summary(run, "simulate")
    assert walked["gait"] == str(out) and walked["steps"] == AMBER2_RUN_STEPS and walked["contact_violations"] == 0


def test_warm_started_optimize_on_atrias_writes_a_gait_simulate_walks(tmp_path):
    """hzd optimize --robot atrias (reference: slip, no subject) starts from the robot's shipped gait
    (its YAML's start:): every row to 1e-6 at once, checked at Zhao's eps = 100 (3 steps back at x^-,
    stable: docs/multi_domain.md's 0.757 against Zhao's 0.7135), an artifact without human data whose
    gait simulate walks (its outputs are the robot's declared ones, read back in a fresh load) and
    export-trajectory writes as CSV."""
    out = tmp_path / "atrias.optimize.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "atrias", "--epsilon", "100", "--max-iterations", "0",
                                      "--workers", "1", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["success"] and summary["max_equality"] < 1e-6 and summary["worst_inequality"] >= -1e-8
    assert summary["step_difference"] < 1e-5 and 0.70 < summary["max_eigenvalue"] < 0.80
    assert summary["subject"] == "slip" and (tmp_path / "atrias.optimize.slip.h5").is_file()
    with h5py.File(out) as h5:
        assert "human" not in h5 and "curves/com_x_slip" in h5
        assert any(k.endswith(f"[step {so.STEPS}]") for k in h5["constraints/equalities"].attrs)
    spec = load_gait(out)
    assert spec.gait.outputs == so.OUTPUTS and spec.initial_state.shape == (38,)
    assert np.max(np.abs(spec.initial_state - load_gait(SHIPPED).initial_state)) < 1e-6
    again = CliRunner().invoke(hzd, ["simulate", str(out), "--steps", "2", "-o", str(tmp_path / "s.h5"), "--json"])
    assert again.exit_code == 0, again.output
    m = json.loads(again.output)
    assert m["steps"] == 2 and m["contact_violations"] == 0
    traj = tmp_path / "atrias.csv"                            # as configs/zhao2016_atrias.yaml exports it
    exported = CliRunner().invoke(hzd, ["export-trajectory", str(out), "--format", "csv", "-o", str(traj)])
    assert exported.exit_code == 0, exported.output
    assert traj.stat().st_size > 1000


@pytest.mark.long
def test_a_gait_unstable_at_zhaos_gain_is_refused_and_nothing_is_written(tmp_path):
    """At Zhao's eps = 100 the gait closest to the SLIP still meets every row of (63), but its Poincare
    map is unstable (largest |lambda| 1.093, docs/multi_domain.md): no artifact and no SLIP reference, an
    error naming the check, exit non-zero."""
    out = tmp_path / "atrias.optimize.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "atrias", "--epsilon", "100", "--max-iterations", "0",
                                      "--start", str(CLOSER), "--workers", "1", "-o", str(out)])
    assert result.exit_code != 0
    assert "unstable: largest Poincare eigenvalue magnitude 1.09" in result.output, result.output
    assert list(tmp_path.iterdir()) == []
