"""The PHZD optimization of Ames 2011: its optimum satisfies Theorem 1 and is the fixed point of
the simulated step; the full-HZD variant keeps y1 through the impact."""

import numpy as np
import pytest

from hzd_cli.io.gait_file import closed_loop_of, load_gait
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


def test_optimum_satisfies_theorem_1(optimized):
    result, _ = optimized
    p = result.result.point
    assert np.max(np.abs(p.c1)) < 1e-8 and np.max(np.abs(p.c2)) < 1e-8
    assert p.c3 < 0
    assert 0 < p.tau_end <= result.data.duration + 1e-12
    assert result.result.correlations["p_hip"] > 0.99


def test_simulated_step_lands_on_the_guard_at_vartheta(optimized):
    _, path = optimized
    spec = load_gait(path)
    loop = closed_loop_of(spec)
    x_end = Simulator(loop, Tolerances(1e-11, 1e-11)).run(spec.initial_state, 1, record=False).step_ends[0]
    n = loop.n
    dq = x_end[:n] - spec.initial_state[:n]
    dq[0] = 0.0                                 # one step further along x
    assert np.max(np.abs(dq)) < 1e-6
    assert np.max(np.abs(x_end[n:] - spec.initial_state[n:])) < 1e-6


@pytest.mark.slow
def test_full_hzd_variant_keeps_y1_through_impact(tmp_path):
    out = tmp_path / "full.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, hzd="full", output=out))
    assert abs(result.result.point.c2_full) < 1e-8
    assert np.max(np.abs(result.result.point.c2)) < 1e-8
