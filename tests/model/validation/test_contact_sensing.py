"""What the replay reads of MuJoCo's contacts: touching at the current state, the forces MuJoCo applied.

After ``mj_step1`` MuJoCo's contact list is current but its constraint forces are not solved yet:
``efc_force`` lies in the arena after the contact list and holds an earlier step's values, shifted
when a contact appears or vanishes. Read there, Bolt's striking foot was seen touching one step
late at every second strike and a vanished contact's force of the previous strike was recorded.
"""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.io.gait_file import closed_loop_of, load_gait, start_state
from hzd_cli.model.validation.contact_sensing import ContactSensor
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.mujoco_model import build_mujoco_robot
from hzd_cli.model.validation.replay import Replay, ReplaySettings
from hzd_cli.stages.export import reconstruct_step
from tests.support.paths import REPO

BOLT_GAIT = REPO / "robots" / "bolt" / "gait_subject1.yaml"


@pytest.fixture(scope="module")
def bolt():
    spec = load_gait(BOLT_GAIT)
    loop = closed_loop_of(spec)
    engine = build_mujoco_robot(loop.robot, loop.system.domains[0].actuators, 0.0, 0.0)
    return spec, loop, engine


def test_the_sensor_reads_the_forces_mujoco_applies_over_each_step_and_touching_by_geometry(bolt):
    """From the gait's fixed point (the swing foot on the ground before its strike), 30 physics steps
    without torques across the strike: after mj_step2 the sensor's forces are those of a separate
    mj_forward at the step's start state; touching after mj_step1 is a penetrating sphere (which may
    take no force while it leaves the ground), and the striking foot takes force from the first step."""
    spec, loop, engine = bolt
    mj = mujoco_module()
    model, data, probe = engine.model, engine.new_data(), engine.new_data()
    x0 = start_state(spec, loop)
    engine.set_state(data, x0[:loop.n], x0[loop.n:])
    sensor = ContactSensor(engine)
    striking = sensor.roles.index("swing_ankle")
    forces = []
    for _ in range(30):
        mj.mj_step1(model, data)
        reading = sensor.read(data)
        mj.mj_copyData(probe, model, data)
        mj.mj_forward(model, probe)
        expected = sensor.normal_forces(probe)
        mj.mj_step2(model, data)
        np.testing.assert_allclose(sensor.normal_forces(data), expected, rtol=1e-9, atol=1e-9)
        np.testing.assert_array_equal(reading.touching, reading.depth > 0.0)
        assert np.all(reading.touching[expected > 0.0])               # force only where a sphere penetrates
        forces.append(expected)
    forces = np.array(forces)
    assert forces[0, striking] > 50.0                                 # the strike from the first step [N]
    assert np.all(forces[:, 1 - striking] >= 0.0)


def test_the_replay_sees_each_foot_strike_at_the_first_step_its_sphere_penetrates(bolt):
    """Three steps of Bolt under io: the physics step of each strike within the walk (one of each foot)
    is the first whose state has the striking sphere in the ground (no left/right difference)."""
    spec, loop, engine = bolt
    trajectory = reconstruct_step(loop, start_state(spec, loop), 500.0)
    record = Replay(engine, loop, trajectory, ReplaySettings(3, 0.0, 0.0, "io")).run(start_state(spec, loop))
    assert record.steps_walked == 3
    roles = set()
    for strike in record.strikes[1:-1]:          # the last one ends the record
        k = record.roles.index(strike.role)
        at = int(np.flatnonzero(np.isclose(record.t, strike.time))[0])
        assert record.depth[at, k] > 0.0 and record.depth[at - 1, k] == 0.0
        roles.add(strike.role)
    assert roles == {"stance_ankle", "swing_ankle"}
