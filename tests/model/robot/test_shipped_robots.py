"""The shipped robots AMBER2, ATRIAS and Bolt as the model builds them: documented masses, degrees of
freedom and actuation by Zhao's counting, committed URDFs, segment data, closures, relabelling."""

from __future__ import annotations

import importlib.util
import sys

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.io.robot_library import ROBOTS_DIR
from hzd_cli.model.dynamics.hybrid_system import swap_role
from hzd_cli.model.robot.kinematics import RobotKinematics
from tests.support.shipped_robots import ROBOTS, configuration_on, robot, system


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_robot_loads_with_its_documented_mass(name):
    r = robot(name)
    assert r.total_mass == pytest.approx(ROBOTS[name][1], rel=1e-9)
    assert (ROBOTS_DIR / name / "README.md").is_file()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(-0.8, 0.8, r.nq)
        M = pin.crba(r.model, r.dynamics_data, q)
        M = np.triu(M) + np.triu(M, 1).T
        assert np.min(np.linalg.eigvalsh(M)) > 0
        assert M[0, 0] == pytest.approx(r.total_mass) and M[1, 1] == pytest.approx(r.total_mass)


def test_degrees_of_freedom_by_zhao_counting():
    """n = coordinates - loop closures: AMBER2 3 + 6, ATRIAS 3 + 4 + 4 (Zhao Ex. 6), Bolt 3 + 4."""
    assert {n: robot(n).nv - robot(n).closure_matrix.shape[0] for n in ROBOTS} == {"amber2": 9, "atrias": 11, "bolt": 7}


def test_actuation_types_by_zhao_counting():
    assert [d.actuation for d in system("amber2").domains] == ["over", "full", "under"]
    assert [d.actuation for d in system("atrias").domains] == ["under", "under"]
    assert [d.actuation for d in system("bolt").domains] == ["under"]


@pytest.mark.parametrize("name", ["amber2", "atrias"])
def test_committed_urdf_is_the_generators_output(name):
    path = ROBOTS_DIR / name / "make_urdf.py"
    spec = importlib.util.spec_from_file_location(f"{name}_make_urdf", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    assert getattr(module, f"{name}_urdf")() == (ROBOTS_DIR / name / f"{name}.urdf").read_text()


def test_amber2_segments_follow_winters_fractions():
    r = robot("amber2")
    masses = {r.model.names[j]: r.model.inertias[j].mass for j in range(1, r.model.njoints)}
    assert masses["left_hip"] == pytest.approx(0.100 * 70.0) and masses["right_knee"] == pytest.approx(0.0465 * 70.0)
    assert masses["left_ankle"] == pytest.approx(0.0145 * 70.0)
    assert r.lengths["thigh"] == pytest.approx((0.530 - 0.285) * 1.70)
    assert r.lengths["shank"] == pytest.approx((0.285 - 0.039) * 1.70)
    hip = r.point_position(r.neutral, "hip") - r.point_position(r.neutral, "stance_heel")
    assert hip[1] == pytest.approx(0.530 * 1.70)                 # the hip stands at 0.530 H


def test_atrias_motor_sees_the_reflected_rotor_inertia():
    """Along the gear closure (rotor = 50 motor) the motor coordinate carries J_gear + 50^2 J_rotor."""
    r = robot("atrias")
    M = pin.crba(r.model, r.dynamics_data, r.neutral)
    M = np.triu(M) + np.triu(M, 1).T
    e = np.zeros(r.nv)
    e[r.coordinate_index("left_thigh_motor")], e[r.coordinate_index("left_thigh_rotor")] = 1.0, 50.0
    assert e @ M @ e == pytest.approx(2.85377e-3 + 2500 * 1.5e-3)
    assert np.allclose(r.closure_matrix @ e, 0.0)


def test_atrias_parallelogram_closes_where_the_closures_hold():
    r = robot("atrias")
    q = configuration_on(r, ("stance_foot",))
    pin.framesForwardKinematics(r.model, r.data, q)
    for side in ("left", "right"):
        a = r.data.oMf[r.model.getFrameId(f"{side}_lower_leg_pin")].translation
        b = r.data.oMf[r.model.getFrameId(f"{side}_four_bar_pin")].translation
        np.testing.assert_allclose(a, b, atol=1e-12)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_relabelling_twice_is_the_identity_and_swaps_the_legs(name):
    r = robot(name)
    R = r.relabel
    np.testing.assert_array_equal(R @ R, np.eye(r.nq))
    q = np.random.default_rng(6).uniform(-0.5, 0.5, r.nq)
    kin, kin_r = RobotKinematics(r, q, np.zeros(r.nv)), RobotKinematics(r, R @ q, np.zeros(r.nv))
    pairs = [s for s in {**r.description.segments, **r.description.feet} if s.startswith("stance_")]
    assert pairs
    for stance in pairs:
        swing = swap_role(stance)
        assert kin_r.pitch(stance).value == pytest.approx(kin.pitch(swing).value, abs=1e-13)
        assert kin_r.pitch(swing).value == pytest.approx(kin.pitch(stance).value, abs=1e-13)
    q_closed = configuration_on(r, system(name).domains[-1].contacts)
    np.testing.assert_allclose(r.closure_matrix @ (R @ q_closed), 0.0, atol=1e-12)  # closures kept
