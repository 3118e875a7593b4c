"""The hybrid system's domain cycle: reset maps, actuation types, per-domain outputs, edges the
domains cannot take."""

from __future__ import annotations

import pytest

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints
from tests.support.amber2 import amber2, start
from tests.support.kneed_biped import pinned_state, robot_files


def test_a_guard_state_maps_into_the_next_domain(biped):
    system = HybridSystem(biped, "full")
    q, v = pinned_state(biped, {"left_thigh_pitch": -0.3, "right_thigh_pitch": 0.3}, [-1.2, 0.1, 0.2, -1.0])
    assert biped.point_position(q, "swing_ankle")[1] == pytest.approx(0.0, abs=1e-15)  # both feet down
    qp, vp, impact = system.reset(0, q, v)
    kin = RobotKinematics(biped, qp, vp)
    x, z = kin.point("stance_ankle")                      # the old swing foot, now stance
    assert abs(z.value) < 1e-12 and abs(x.rate) < 1e-10 and abs(z.rate) < 1e-10
    assert kin.point("swing_ankle")[1].value == pytest.approx(0.0, abs=1e-12)
    assert kin.point("swing_ankle")[1].rate > 0          # the trailing foot lifts off


def test_actuation_types_by_zhao_counting(biped):
    assert HybridSystem(biped, "full").domains[0].actuation == "full"
    assert HybridSystem(biped, "under").domains[0].actuation == "under"


def test_impact_that_the_next_domain_does_not_hold(tmp_path):
    def edit(d):
        d["hybrid"]["full"][0]["reset"]["relabel"] = False
    robot = load_robot(robot_files(tmp_path, edit))
    with pytest.raises(RobotModelError, match="does not hold"):
        HybridSystem(robot, "full")


def test_domains_take_their_outputs_from_the_yaml():
    _, gait, _, _, _ = start()
    subsets = [gait.outputs_of(i) for i in range(3)]
    assert subsets[0] == ("theta_sa", "theta_sk", "theta_tor", "theta_nsf")
    assert set(subsets[1]) == {"theta_sk", "theta_nsk", "theta_hip", "theta_tor", "theta_nsf"}
    assert len(subsets[2]) == 6
    # y1 + 4 outputs for the 9 - 4 degrees of freedom of v+, y1 + 5 for the 6 of v^i, one per motor in v-
    for domain, names in zip(amber2().domains, subsets):
        free = amber2().robot.nv - domain.n_constraints
        expected = len(domain.actuators) if domain.actuation == "under" else free - 1
        assert len(names) == expected


def test_a_domain_output_the_gait_lacks_names_the_cycle():
    _, gait, _, _, _ = start()
    partial = gait.__class__(gait.velocity_output, gait.v_hip, gait.outputs[:2], dict(gait.functions),
                             {n: gait.params[n] for n in gait.outputs[:2]})
    with pytest.raises(RobotModelError, match="domain 'post_impact' controls output 'theta_tor'"):
        amber2().gait_for(partial)


def test_the_toe_strike_holds_the_trailing_toe_and_releases_it_at_rest():
    """``reset: {holds: [swing_toe]}``: the minor impact holds the trailing toe with the stance foot;
    afterwards it is at rest, both stance-foot points too, and its impulse is one of the impact's."""
    system, robot = amber2(), amber2().robot
    n = robot.nq
    _, gait, p0, shares, data = start()
    points = SurfacePoints(system)
    cond = SurfaceConditions(hip=p0 + gait.v_hip * shares[1] * data.duration, speed=gait.v_hip,
                             contact_x=(("swing_toe", -0.35),))
    x = points.point(0, gait, p0, cond, points.seed("stance_heel"))
    q, v, impact = system.reset(0, x[:n], x[n:])
    assert set(impact.rows) == {"stance_heel", "stance_toe_vertical", "swing_toe"}
    kin = RobotKinematics(robot, q, v)
    for point in ("swing_toe", "stance_heel", "stance_toe"):
        assert abs(kin.point(point)[1].rate) < 1e-10
    assert abs(kin.point("swing_toe")[0].rate) < 1e-10
