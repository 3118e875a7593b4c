"""hzd export-trajectory: the exported step reproduces the outputs (kneed biped) and is the closed
loop's step through AMBER2's three domains."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.gait_file import load_gait
from tests.support.amber2 import SHIPPED_GAIT, amber2


def test_trajectory_reproduces_the_outputs_at_the_samples(exported):
    assert exported["h5"]["max_output_error"] < 1e-8
    assert exported["h5"]["method"].startswith("reconstruction")


@pytest.mark.parametrize("fmt", ["h5", "csv", "yaml"])
def test_export_of_the_multi_domain_gait_is_its_closed_loop_step(fmt, tmp_path: Path):
    """export-trajectory on AMBER2: one step through the three domains in order, labelled, ending at
    x^- again (the designed step is the closed loop's), torques within the bounds; every format reads back."""
    from hzd_cli.io.trajectory_file import read_trajectory
    target = tmp_path / f"amber2.{fmt}"
    result = CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", fmt, "-o", str(target)])
    assert result.exit_code == 0, result.output
    traj = read_trajectory(target)
    assert traj.domain is not None and list(np.unique(traj.domain)) == [0, 1, 2]
    assert np.all(np.diff(traj.domain) >= 0) and np.all(np.diff(traj.t) >= 0)
    x_minus = load_gait(SHIPPED_GAIT).initial_state
    n = amber2().robot.nq
    assert np.max(np.abs(traj.q[-1][1:] - x_minus[1:n])) < 1e-6             # up to the frame's x origin
    assert np.max(np.abs(traj.v[-1] - x_minus[n:])) < 1e-5
    assert np.max(np.abs(traj.u)) <= 150.0
    assert traj.domain_names == ["post_impact", "intermediate", "pre_impact"]
