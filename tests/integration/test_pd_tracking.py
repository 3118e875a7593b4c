"""Export a trajectory, then walk it with PD tracking (Zhao (54)): the kneed biped with and without
feed-forward, AMBER2 through its three domains."""

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.amber2 import SHIPPED_GAIT

#: Every test here takes more than 10 s (docs/testing.md).
pytestmark = pytest.mark.slow


@pytest.mark.parametrize("feedforward", [True, False], ids=["pd+feedforward", "pure-pd-(54)"])
def test_pd_tracking_walks(gait, exported, feedforward, tmp_path):
    """The exported step tracked by PD through two steps (so through an impact and the step after it):
    admissible, with the tracking error of each law within its bound (pure PD's gains are stiff, so its
    integration takes small steps: each simulated step is costly)."""
    args = ["simulate", str(gait), "--controller", "pd", "--trajectory", exported["h5"]["files"]["artifact"],
            "--steps", "2", "-o", str(tmp_path / "pd.h5"), "--json"]
    # Zhao's pure PD law needs stiffer gains than PD with the nominal torques fed forward; with the
    # torques fed forward the loop is not stiff, and integrator tolerance 1e-8 gives the same walk; pure
    # PD's stiff loop gives it at 1e-9 (tracking RMS as at 1e-10 to 5e-14), not at 1e-8
    extra = ["--rtol", "1e-8", "--atol", "1e-8"] if feedforward else [
        "--no-feedforward", "--kp", "3000", "--kd", "150", "--rtol", "1e-9", "--atol", "1e-9"]
    result = CliRunner().invoke(hzd, args + extra)
    assert result.exit_code == 0, result.output
    m = json.loads(result.output)
    assert m["steps"] == 2 and m["contact_violations"] == 0
    bound = 1e-6 if feedforward else 0.2
    assert max(m["tracking_rms"].values()) < bound


def test_pd_tracking_of_the_exported_multi_domain_step_walks(tmp_path: Path):
    """simulate --controller pd on AMBER2: Zhao's (54) with feed-forward in each domain, on that
    domain's part of the exported step, walks the gait again (same steps, admissible, errors ~0),
    although the heel's force vanishes a little after its nominal phase (the reference goes on)."""
    traj = tmp_path / "amber2.csv"          # the CSV's header names the domains, as h5 and yaml do
    assert CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", "csv",
                                    "-o", str(traj)]).exit_code == 0
    result = CliRunner().invoke(hzd, ["simulate", str(SHIPPED_GAIT), "--controller", "pd", "--trajectory", str(traj),
                                      "--steps", "2", "--rtol", "1e-8", "--atol", "1e-8", "-o", str(tmp_path / "pd.h5"),
                                      "--json"])
    assert result.exit_code == 0, result.output
    m = json.loads(result.output)
    assert m["steps"] == 2 and m["contact_violations"] == 0 and m["min_normal_force"] > 4.0
    assert max(m["tracking_rms"].values()) < 1e-6
