"""The hybrid system's domain cycle: reset maps (the impact, then the relabelling involution R),
actuation types by Zhao's counting on every robot, per-domain outputs, and cycles that are refused
(an impact establishing a contact the next domain does not hold, an undeclared cycle)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from hzd_cli.errors import RobotModelError
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.dynamics.impact import plastic_impact
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.zero_dynamics.surface_point import SurfaceConditions, SurfacePoints
from tests.support.amber2 import amber2, start
from tests.support.kneed_biped import pinned_state, robot_files
from tests.support.shipped_robots import (
    configuration_on,
    cycle,
    held_after,
    state_on,
    striking_state,
)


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


# -- every robot's cycle ------------------------------------------------------------------------------
#: Zhao's counting (Sect. III-B: m actuators against n - n_c) per robot and cycle, in cycle order
#: (Ames 2011 Sect. 6; Zhao Ex. 3, Ex. 4; robots/bolt/README.md).
ACTUATION = {("kneed_biped", "full"): ["full"], ("kneed_biped", "under"): ["under"],
             ("amber2", "multi_domain"): ["over", "full", "under"], ("atrias", "multi_domain"): ["under", "under"],
             ("bolt", "under"): ["under"]}
#: Every edge of the robots' default cycles, (robot, index of the domain it leaves).
EDGES = [(name, i) for name in ("kneed_biped", "amber2", "atrias", "bolt") for i in range(len(cycle(name)))]


@pytest.mark.parametrize("name,variant", sorted(ACTUATION))
def test_actuation_types_by_zhaos_counting_on_every_robot(name, variant):
    """Each domain's type from m = rank B against n - n_c, n_c counted independently of the contact
    types' table: the rank of the constraint Jacobian (closures and contacts) at a configuration on
    the domain's contacts."""
    sys_ = cycle(name, variant)
    r = sys_.robot
    assert [d.actuation for d in sys_.domains] == ACTUATION[name, variant]
    for d in sys_.domains:
        J, *_ = contact_constraints(RobotKinematics(r, configuration_on(r, d.contacts), np.zeros(r.nv)), d.contacts)
        n_c, m = np.linalg.matrix_rank(J), np.linalg.matrix_rank(d.B)
        assert d.n_constraints == n_c and m == len(d.actuators) == d.B.shape[1]
        free = r.nv - n_c
        assert d.actuation == ("full" if m == free else "under" if m < free else "over"), (d.name, m, free)


@pytest.mark.parametrize("name,index", [e for e in EDGES if cycle(e[0]).domains[e[1]].spec.relabel])
def test_a_relabelling_reset_is_the_impact_then_the_involution_r(name, index):
    """(q+, v+) = (R q-, R v_impact): R is a signed permutation with R R = I, so relabelling the
    reset's state again gives back the configuration and the impact's velocity in the old labels."""
    sys_ = cycle(name)
    r, R = sys_.robot, sys_.robot.relabel
    q, v = striking_state(sys_, index)
    q_plus, v_plus, impact = sys_.reset(index, q, v)
    assert np.all(np.isin(R, (-1.0, 0.0, 1.0)))
    assert np.all(np.count_nonzero(R, axis=0) == 1) and np.all(np.count_nonzero(R, axis=1) == 1)
    np.testing.assert_array_equal(R @ R, np.eye(r.nq))
    np.testing.assert_allclose(impact.v_plus, plastic_impact(r, q, v, held_after(sys_, index)).v_plus, atol=1e-12)
    np.testing.assert_array_equal(q_plus, R @ q)
    np.testing.assert_array_equal(v_plus, R @ impact.v_plus)
    np.testing.assert_array_equal(R @ q_plus, q)
    np.testing.assert_array_equal(R @ v_plus, impact.v_plus)


@pytest.mark.parametrize("name,index", [e for e in EDGES if not cycle(e[0]).domains[e[1]].spec.relabel])
def test_an_edge_without_relabelling_keeps_the_labels(name, index):
    """AMBER2's toe strike: the impact's velocity, the same configuration; a smooth edge (AMBER2's heel
    lift, ATRIAS's lift-off): the identity, and no impact."""
    sys_ = cycle(name)
    spec = sys_.domains[index].spec
    q, v = striking_state(sys_, index) if spec.impact else state_on(name, spec.name)
    q_plus, v_plus, impact = sys_.reset(index, q, v)
    np.testing.assert_array_equal(q_plus, q)
    if spec.impact:
        np.testing.assert_allclose(v_plus, plastic_impact(sys_.robot, q, v, held_after(sys_, index)).v_plus,
                                   atol=1e-12)
        assert np.max(np.abs(v_plus - v)) > 1e-3               # the impact did change the velocity
    else:
        assert impact is None
        np.testing.assert_array_equal(v_plus, v)


def amber2_files(tmp_path: Path, edit) -> Path:
    """A copy of AMBER2's YAML (its URDF by absolute path, no design) with ``edit`` applied."""
    raw = yaml.safe_load((ROBOTS_DIR / "amber2" / "robot.yaml").read_text())
    raw["urdf"] = {"file": str(ROBOTS_DIR / "amber2" / "amber2.urdf")}
    raw.pop("design")
    edit(raw)
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def _no_relabel(d):
    d["hybrid"]["full"][0]["reset"]["relabel"] = False


def _heel_strike_on_the_toe(d):
    d["hybrid"]["multi_domain"][2]["reset"]["impact"] = ["swing_toe"]


@pytest.mark.parametrize("files, variant, domain, contact, following", [
    (lambda tmp: robot_files(tmp, _no_relabel), "full", "single_support", "swing_foot", "single_support"),
    (lambda tmp: amber2_files(tmp, _heel_strike_on_the_toe), "multi_domain", "pre_impact", "stance_toe",
     "post_impact"),
], ids=["kneed_biped-strike-without-relabelling", "amber2-strike-on-the-toe"])
def test_an_impact_onto_a_contact_the_next_domain_does_not_hold_is_refused_naming_the_domain(
        tmp_path, files, variant, domain, contact, following):
    """The kneed biped's strike without relabelling lands on swing_foot, but single support holds only
    stance_foot; AMBER2's heel strike moved to the swing toe becomes stance_toe after relabelling, which
    post_impact (stance heel, swing toe) does not hold. The error names the domain the impact leaves,
    the contact, the next domain, the cycle and the YAML file."""
    path = files(tmp_path)
    robot = load_robot(path)
    message = (f"the impact leaving domain '{domain}' establishes contact '{contact}', which the next domain "
               f"'{following}' does not hold")
    with pytest.raises(RobotModelError, match=re.escape(message)) as error:
        HybridSystem(robot, variant)
    assert error.value.name == f"hybrid.{variant}" and str(error.value.file) == str(path)


def test_a_cycle_the_robot_does_not_declare_is_refused_naming_its_cycles(biped):
    message = "robot has no domain cycle 'walk'; cycles: full, under"
    with pytest.raises(RobotModelError, match=re.escape(message)) as error:
        HybridSystem(biped, "walk")
    assert error.value.name == "hybrid"
