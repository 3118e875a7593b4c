"""The event-driven simulator: each domain ends where its guard crosses zero downwards, the segments
chain through the reset maps, a passive flow conserves energy to the integration tolerance, and a
run that leaves the admissible set stops with a SimulationError that names step, time, domain and
reason."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from hzd_cli.errors import SimulationError
from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation import simulator
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from tests.support.amber2 import SHIPPED_GAIT
from tests.support.kneed_biped import pinned_state
from tests.support.paths import REPO

#: The kneed biped's gait of Ames 2011 Table 2 (subject 1): one domain, a step of 0.53 s.
TABLE2 = REPO / "configs" / "ames2011_table2_s1_gait.yaml"
#: Gait and number of steps of each simulated walk.
WALKS = {"kneed_biped": (TABLE2, 2), "amber2": (SHIPPED_GAIT, 1)}


class Passive:
    """A controller that applies no torque (``ClosedLoop`` takes anything with this ``control``)."""

    def control(self, outputs, dynamics, kinematics, check):
        return np.zeros(dynamics.A.shape[1])


def passive(loop: ClosedLoop) -> ClosedLoop:
    return ClosedLoop(loop.system, loop.gait, loop.epsilon, controllers=[Passive() for _ in loop.system.domains])


@pytest.fixture(scope="module")
def table2():
    spec = load_gait(TABLE2)
    return spec, closed_loop_of(spec)


@pytest.fixture(scope="module", params=sorted(WALKS))
def walk(request):
    """(closed loop, steps asked for, trajectory) of a checked walk from the gait's fixed point: the
    kneed biped's two steps (a height guard), AMBER2's one step (height and heel-force guards)."""
    path, steps = WALKS[request.param]
    spec = load_gait(path)
    loop = closed_loop_of(spec)
    return loop, steps, Simulator(loop).run(start_state(spec, loop), steps)


def test_every_domain_ends_where_its_guard_crosses_zero_downwards(walk):
    """The last sample of each segment lies on the guard (a height to 1e-9 m, a normal force to 1e-7 of
    its size), the guard is positive at every sample before (no earlier crossing stepped over), and a
    striking point moves down."""
    loop, _, trajectory = walk
    n = loop.n
    for seg in trajectory.segments:
        domain = loop.system.domains[seg.domain]
        kind, target = domain.spec.guard
        h = np.array([loop.guard(seg.domain, x, seg.tau_start, None) for x in seg.x])
        scale = 1.0 if kind == "height" else np.max(np.abs(h))
        assert abs(h[-1]) < (1e-9 if kind == "height" else 1e-7) * scale, (domain.name, h[-1])
        assert np.all(h[1:-1] > 0.0), domain.name
        if kind == "height":
            assert RobotKinematics(loop.robot, seg.x[-1][:n], seg.x[-1][n:]).point(target)[1].rate < 0.0


def test_the_segments_chain_through_the_reset_maps(walk):
    """Each segment's x_plus is the reset map of its last state; the next domain of the cycle starts
    there at the same time; a step ends at a relabelling reset, and the run has as many as asked."""
    loop, steps, trajectory = walk
    system, n = loop.system, loop.n
    segments = trajectory.segments
    assert len(segments) == steps * len(system)
    for seg in segments:
        q, v, _ = system.reset(seg.domain, seg.x[-1][:n], seg.x[-1][n:])
        np.testing.assert_allclose(seg.x_plus, np.concatenate([q, v]), atol=1e-12)
        assert seg.relabels == system.domains[seg.domain].spec.relabel
    for seg, following in zip(segments, segments[1:]):
        assert following.domain == system.next_index(seg.domain) and following.t[0] == seg.t[-1]
        np.testing.assert_allclose(following.x[0], seg.x_plus, atol=1e-12)
        assert following.step == seg.step + int(seg.relabels)
    assert len(trajectory.step_ends) == steps and segments[-1].relabels


def test_a_passive_flow_conserves_energy_to_the_integration_tolerance(table2):
    """No torques, the stance foot held, the swing leg forward and rising: kinetic plus potential
    energy stays constant up to the swing foot's strike while the kinetic energy changes by tens of
    joules; the drift is integration error (100 times tighter tolerances shrink it tenfold at least)."""
    _, loop = table2
    flow_loop, robot, n = passive(loop), loop.robot, loop.n
    q, v = pinned_state(robot, {"left_thigh_pitch": -0.2, "left_knee": 0.05, "right_thigh_pitch": 0.5,
                                "right_knee": 0.9}, [0.8, 0.0, 1.5, 0.0])
    x0 = np.concatenate([q, v])
    assert robot.point_position(q, "swing_ankle")[1] > 0.05
    drift = {}
    for tol in (1e-8, 1e-10):
        seg = Simulator(flow_loop, Tolerances(tol, tol)).flow(0, x0, 0.0, flow_loop.tau_start(x0), 0)
        energy = np.array([robot.mechanical_energy(x[:n], x[n:]) for x in seg.x])
        kinetic = np.array([pin.computeKineticEnergy(robot.model, robot.dynamics_data, x[:n], x[n:]) for x in seg.x])
        drift[tol] = np.max(np.abs(energy - energy[0]))
    assert np.ptp(kinetic) > 10.0                                  # energy does change form [J]
    assert drift[1e-10] < 1e3 * 1e-10 * abs(energy[0]), drift
    assert drift[1e-10] < 0.1 * drift[1e-8], drift


def test_a_start_without_torques_falls_and_the_run_stops_naming_step_time_domain_and_reason(table2):
    """From the fixed point without torques the trailing leg, just lifted at the foot strike, falls
    back and strikes the ground behind the stance foot in the first step (a scuff): the error carries
    step 0, the strike's time, the domain and the reason, and says them; the flow of that domain alone
    ends at that time with the swing foot behind."""
    spec, loop = table2
    flow_loop, n = passive(loop), loop.n
    x = start_state(spec, loop)
    with pytest.raises(SimulationError) as error:
        Simulator(flow_loop).run(x, 3)
    e = error.value
    assert (e.step, e.domain, e.reason) == (0, "single_support", "scuff")
    assert 0.0 < e.time < 0.5                                       # well inside the step of 0.53 s
    assert e.step == 0 and str(e).startswith(f"step 1, t = {e.time:.4f} s, domain 'single_support': 'swing_ankle' struck the "
                             "ground behind the stance contact")
    q, v, _ = loop.system.reset(0, x[:n], x[n:])
    x_plus = np.concatenate([q, v])
    seg = Simulator(flow_loop).flow(0, x_plus, 0.0, flow_loop.tau_start(x_plus), 0, record=False)
    assert seg.t[-1] == pytest.approx(e.time, abs=1e-9)
    kin = RobotKinematics(loop.robot, seg.x[-1][:n], seg.x[-1][n:])
    assert kin.point("swing_ankle")[0].value < kin.point("stance_ankle")[0].value - 0.1


def test_a_guard_not_reached_within_the_longest_domain_time_stops_the_run(table2):
    """Allowed 0.05 s per domain, a step of 0.53 s stops at 0.05 s, naming the guard and with a hint."""
    spec, loop = table2
    with pytest.raises(SimulationError) as error:
        Simulator(loop, Tolerances(max_domain_time=0.05)).run(start_state(spec, loop), 1)
    e = error.value
    assert (e.step, e.domain, e.reason) == (0, "single_support", "guard_not_reached")
    assert e.time == pytest.approx(0.05, abs=1e-12)
    assert "the guard (height of swing_ankle) was not reached within 0.05 s" in str(e) and e.hint


def test_an_integration_past_the_evaluation_budget_stops_the_run_naming_it(table2, monkeypatch):
    """A flow that needs more evaluations of the dynamics than MAX_EVALUATIONS (here cut to 100, fewer
    than Table 2's step needs) ends as a SimulationError of reason 'integration', at once: a design too
    stiff to integrate (a walking function with a transient of microseconds) is refused, not run for
    hours. With the budget as shipped the same step passes."""
    spec, loop = table2
    Simulator(loop).run(start_state(spec, loop), 1)
    monkeypatch.setattr(simulator, "MAX_EVALUATIONS", 100)
    with pytest.raises(SimulationError) as error:
        Simulator(loop).run(start_state(spec, loop), 1)
    e = error.value
    assert (e.step, e.domain, e.reason) == (0, "single_support", "integration")
    assert "integration stopped after 100 evaluations of the dynamics" in str(e) and 0.0 < e.time < 0.53


#: Ames 2011 Sect. 4's gait without hybrid zero dynamics: its impact leaves the trailing foot moving down.
NONHZD = REPO / "configs" / "ames2011_nonhzd_gait.yaml"
#: The under-actuated kneed biped's gait that `hzd validate` replays (its trailing foot lifts at 1 mm/s).
KNEED_UNDER = REPO / "tests" / "stages" / "validation_kneed_biped_under.yaml"


def released_point_velocity(loop: ClosedLoop, q: np.ndarray, v_plus: np.ndarray, point: str) -> np.ndarray:
    """World (x, z) velocity of a point at (q, v_plus) by central differences of its position along
    v_plus (independent of the frame velocities the simulator reads) [m/s]."""
    model, h = loop.robot.model, 1e-7
    ahead, behind = pin.integrate(model, q, h * v_plus), pin.integrate(model, q, -h * v_plus)
    return (loop.robot.point_position(ahead, point) - loop.robot.point_position(behind, point)) / (2.0 * h)


def test_each_impact_records_how_fast_the_contact_it_releases_lifts_off():
    """The kneed biped's trailing foot (the domain's stance foot, released by the strike): its vertical
    velocity just after every impact, as a difference quotient of its height along the post-impact
    velocity; at this gait's fixed point +1e-3 m/s, the bound of the design's trailing-foot row."""
    spec = load_gait(KNEED_UNDER)
    loop = closed_loop_of(spec)
    n = loop.n
    trajectory = Simulator(loop).run(start_state(spec, loop), 2, record=False)
    for seg in trajectory.segments:
        assert list(seg.lift_off) == ["stance_foot"]
        velocity = released_point_velocity(loop, seg.x[-1][:n], seg.impact.v_plus, "stance_ankle")
        assert seg.lift_off["stance_foot"] == pytest.approx(velocity[1], abs=1e-8)
        assert seg.lift_off["stance_foot"] == pytest.approx(1e-3, abs=1e-7)
        assert velocity[0] == pytest.approx(-0.0476, abs=1e-4)       # sliding back 48 times faster than it rises


def test_an_impact_after_which_the_trailing_foot_moves_into_the_ground_is_recorded_or_refused():
    """The impact model holds the striking foot only; the trailing foot must then leave the ground.
    Ames's non-HZD gait (simulated with pinned contacts, as its experiment is) drives it down at 2.4 and
    3.0 mm/s at the end of its first two steps: recorded as violations at those impacts; a checked run
    from the first step's pre-impact state stops at that reset naming the foot, its speed and the reason."""
    spec = load_gait(NONHZD)
    loop = closed_loop_of(spec)
    pinned = Simulator(loop, unilateral=False).run(start_state(spec, loop), 2, record=False)
    lifts = [v for v in pinned.violations if v.reason == "lift_off"]
    assert [(v.step, v.time) for v in lifts] == [(seg.step, seg.t[-1]) for seg in pinned.segments]
    for seg in pinned.segments:
        assert -0.0035 < seg.lift_off["stance_foot"] < -0.002
    with pytest.raises(SimulationError) as error:
        Simulator(loop).run(pinned.segments[0].x[-1], 1)
    e = error.value
    assert (e.step, e.time, e.domain, e.reason) == (0, 0.0, "single_support", "lift_off")
    assert "'stance_foot' moves into the ground at -0.00236 m/s after the impact on 'swing_foot'" in str(e)
    assert e.hint


def test_a_failed_integration_says_where_the_swing_foot_grazed_the_ground_without_striking():
    """A flow that skims the ground and runs on fails in the integrator; the error names the lowest
    height above the ground after the foot began to come down, and its time. A foot that went below the
    ground, or one still rising, gets no such clause."""
    from types import SimpleNamespace

    from hzd_cli.model.simulation.simulator import closest_approach

    t = np.linspace(0.0, 1.4, 141)
    height = np.where(t < 1.1, 0.2 * np.sin(np.pi * t / 1.03) ** 2 + 3e-5, 0.3)   # down to 0.03 mm near 1.03 s
    sol = SimpleNamespace(t=t, y=height[None, :])
    clause = closest_approach(lambda _t, y: float(y[0]), sol, "swing_ankle")
    k = int(np.argmin(height[10:])) + 10
    assert clause == (f"; 'swing_ankle' came lowest {1e3 * height[k]:.3g} mm above the ground at t = {t[k]:.4f} s "
                      "without striking it")
    assert abs(t[k] - 1.03) < 0.011 and 1e3 * height[k] < 0.05
    below = SimpleNamespace(t=t, y=(height - 1e-4)[None, :])
    rising = SimpleNamespace(t=t, y=(0.01 + t)[None, :])
    assert closest_approach(lambda _t, y: float(y[0]), below, "swing_ankle") == ""
    assert closest_approach(lambda _t, y: float(y[0]), rising, "swing_ankle") == ""
