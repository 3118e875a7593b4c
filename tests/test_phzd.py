"""Theorem 1 of Ames 2011: closed-form PHZD constraints, the optimization and its fixed point."""

import dataclasses
import json

import numpy as np
import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.gait_file import closed_loop_of, load_gait
from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.zero_dynamics.hybrid_zero_dynamics import (
    HybridZeroDynamics,
    angular_momentum_about,
)
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"


@pytest.fixture(scope="module")
def optimized(tmp_path_factory):
    out = tmp_path_factory.mktemp("opt") / "gait.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, output=out))
    return result, out


def table2_residuals(placement):
    spec = load_gait(REPO / "configs" / "ames2011_table2_s1_gait.yaml")
    system = HybridSystem(load_robot("kneed_biped", published_parameters("ames_s1", placement)), "full")
    p = PHZDConstraints(system).point(spec.gait)
    return p.c1, p.c2


def test_published_table2_satisfies_c1_c2_to_its_rounding_with_point_masses():
    """Bounds: first-order effect of rounding the printed parameters (half a unit of the last
    digit) and the printed masses and lengths (Fig. 2(b)), measured in bench/../ and here."""
    c1, c2 = table2_residuals("ames")
    assert np.max(np.abs(c1)) < 3e-3          # rad (or slope): bound from rounding ~2.5e-3
    assert np.max(np.abs(c2)) < 0.1           # rad/s: bound from rounding ~0.1
    _, c2_winter = table2_residuals("winter")
    assert np.max(np.abs(c2_winter)) > 1.0    # Winter's placement leaves (C2) off by order one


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


def test_full_hzd_variant_keeps_y1_through_impact(tmp_path):
    out = tmp_path / "full.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, hzd="full", output=out))
    assert abs(result.result.point.c2_full) < 1e-8
    assert np.max(np.abs(result.result.point.c2)) < 1e-8


def test_impossible_step_time_is_a_clear_error_and_writes_nothing(tmp_path):
    out = tmp_path / "never.h5"
    result = CliRunner().invoke(hzd, ["optimize", "--subject", str(SUBJECT), "-o", str(out), "--starts", "1",
                                      "--max-step-time", "0.0005"])
    assert result.exit_code != 0
    assert "single_support" in result.output and "tau(vartheta) <= max step time" in result.output
    assert not out.exists()


def test_restricted_poincare_map_matches_simulation(optimized):
    """zeta at the end of an under-actuated step equals delta^2 zeta- + W (a quadrature) to 1e-4."""
    _, path = optimized
    spec = load_gait(path)
    system = HybridSystem(spec.robot.build(), "under")
    constraints = PHZDConstraints(system)
    point = constraints.point(spec.gait)
    point = dataclasses.replace(point, v_minus=1.6 * point.v_minus)     # fast enough to finish the step
    point = dataclasses.replace(point, v_plus=system.reset(0, point.q_minus, point.v_minus)[1])
    r = HybridZeroDynamics(system, constraints).restricted_map(spec.gait, point)
    assert r.zeta_min > 0
    loop = ClosedLoop(system, spec.gait.with_tau_offset(point.tau_start), 20.0)
    x = Simulator(loop, Tolerances(1e-11, 1e-11)).run(point.x_minus, 1, record=False, check=False).step_ends[0]
    robot, n = system.robot, system.robot.nq
    zeta_end = 0.5 * angular_momentum_about(robot, x[:n], x[n:], robot.point_position(x[:n], "stance_ankle")) ** 2
    assert zeta_end == pytest.approx(r.eigenvalue * r.zeta_minus + r.work, rel=1e-4)


def test_cli_optimize_simulate_stability_end_to_end(optimized, tmp_path):
    _, path = optimized
    runner = CliRunner()
    sim = runner.invoke(hzd, ["simulate", str(path), "--steps", "10", "-o", str(tmp_path / "s.h5"), "--json"])
    assert sim.exit_code == 0, sim.output
    m = json.loads(sim.output)
    assert m["steps"] == 10 and m["max_abs_y2"] < 1e-5
    assert abs(m["y1_before_impact"][-1]) < 1e-6                  # y1 converges within every step
    assert m["contact_violations"] == 0
    st = runner.invoke(hzd, ["stability", str(path), "-o", str(tmp_path / "st.h5"), "--json"])
    assert st.exit_code == 0, st.output
    s = json.loads(st.output)
    assert s["stable"] and s["max_magnitude"] < 1
    assert s["distance_to_given_point"] < 1e-6
    assert s["contraction_of_perturbed_simulation"] < 1


def test_under_actuated_gait_is_periodic_and_stable(tmp_path):
    """Ames Sect. 6: without ankle torque the optimizer's point is a fixed point of a stable orbit."""
    out = tmp_path / "under.h5"
    result = run_optimize(OptimizeConfig(subject=SUBJECT, actuation="under", starts=1, output=out))
    assert result.result.success
    runner = CliRunner()
    st = runner.invoke(hzd, ["stability", str(out), "-o", str(tmp_path / "st.h5"), "--json", "--no-verify"])
    assert st.exit_code == 0, st.output
    s = json.loads(st.output)
    assert s["stable"] and s["distance_to_given_point"] < 1e-6


def test_speed_and_step_length_targets_are_met(tmp_path):
    fast = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, speed=1.2, output=tmp_path / "v.h5"))
    assert fast.spec.gait.v_hip == pytest.approx(1.2, abs=1e-9)
    long = run_optimize(OptimizeConfig(subject=SUBJECT, starts=1, step_length=0.6, output=tmp_path / "L.h5"))
    assert long.step_length == pytest.approx(0.6, abs=1e-8)
