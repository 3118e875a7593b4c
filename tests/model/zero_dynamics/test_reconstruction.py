"""The PHZD reconstruction (43) with the closed-form hip evolution (53), as exported, against the
simulated closed loop."""

import numpy as np
import pytest

from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.io.trajectory_file import read_trajectory
from hzd_cli.model.simulation.simulator import Simulator, Tolerances


def test_reconstruction_matches_the_simulated_gait(gait, exported):
    """(43) with the closed-form hip evolution (53) is the IO controller's motion on PZ."""
    traj = read_trajectory(exported["h5"]["files"]["artifact"])
    spec = load_gait(gait)
    loop = closed_loop_of(spec)
    seg = Simulator(loop, Tolerances(1e-11, 1e-11), samples_per_second=400.0).run(
        start_state(spec, loop), 1).segments[0]
    n = loop.n
    assert seg.t[-1] - seg.t[0] == pytest.approx(traj.step_time, abs=1e-7)
    np.testing.assert_allclose(seg.x[:, n:][:, 2:], traj.v[:, 2:], atol=2e-5)
    np.testing.assert_allclose(seg.x[:, 2:n], traj.q[:, 2:], atol=1e-6)
