"""The SLIP-inspired stage keeps only a gait that passes the product's check (issue 17): its
simulated step returns to x^- and its Poincare map is stable at the run's eps. A run at Zhao's
eps = 100 from robots/atrias/gait_slip.yaml, which is unstable there, is the long test of
tests/integration/test_warm_started_optimize.py; here the refusal's contract, cheaply."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hzd_cli.errors import InfeasibleError
from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.io.robot_library import ROBOTS_DIR, RobotChoice, load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.design_check import DesignCheck, check_orbit
from hzd_cli.model.stability.poincare import StabilityResult
from hzd_cli.stages import optimize_slip_inspired as stage
from hzd_cli.stages.optimize_config import OptimizeConfig

GAIT = ROBOTS_DIR / "atrias" / "gait_slip.yaml"


def test_an_orbit_that_does_not_return_to_its_start_is_refused_before_its_map_is_linearized():
    """From x^- with the torso's pitch rate 0.02 rad/s off, the step does not end at that state: the
    check names the periodicity and leaves the Poincare map (its costly part) uncomputed."""
    spec = load_gait(GAIT)
    loop = closed_loop_of(spec, 50.0)
    x = start_state(spec, loop).copy()
    x[loop.n + loop.robot.coordinate_index("base_pitch")] += 0.02
    check = check_orbit(loop, x)
    assert check.failure is None and check.simulated_steps == 3
    assert not check.simulated and not check.passed and check.stability is None
    assert "differs from x^- at the step's end" in check.reason()


def test_a_gait_that_fails_its_check_writes_neither_the_artifact_nor_the_slip_reference(tmp_path: Path,
                                                                                        monkeypatch):
    """The shipped gait meets every row at once; with the check answering 'unstable', the stage raises
    an error naming the domain, the eps and the eigenvalue, and leaves the output folder empty. The
    problem's steps ran at SOLVE_EPSILON, the check at --epsilon."""
    unstable = StabilityResult(np.zeros(38), np.eye(2), np.array([1.2, 0.5]), 0, 0.0, 0.0, 1e-4, None)
    answer = DesignCheck(1e-7, 0.0, 3, None, unstable, None)
    seen, solved = [], []
    monkeypatch.setattr(stage, "check_orbit", lambda loop, x: seen.append(loop.epsilon) or answer)
    solve = stage.optimize_slip_inspired
    monkeypatch.setattr(stage, "optimize_slip_inspired",
                        lambda *args, **kwargs: solved.append(kwargs["epsilon"]) or solve(*args, **kwargs))
    config = OptimizeConfig(robot="atrias", epsilon=100.0, max_iterations=0, workers=1,
                            output=tmp_path / "atrias.optimize.h5")
    system = HybridSystem(load_robot("atrias"), "multi_domain")
    with pytest.raises(InfeasibleError, match=r"failed its check at eps = 100: the gait is unstable.*1\.2000") as error:
        stage.run_slip_inspired(config, RobotChoice("atrias"), system)
    assert error.value.domain == "single_support" and seen == [100.0] and solved == [stage.SOLVE_EPSILON]
    assert list(tmp_path.iterdir()) == []
