"""The engine settings reach the MuJoCo copy: every contact sphere gets the contacts' solref."""

from __future__ import annotations

import numpy as np

from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.validation.engine_settings import EngineSettings
from hzd_cli.model.validation.mujoco_model import build_mujoco_robot


def test_each_contact_sphere_has_the_contact_time_constant_and_damping_ratio():
    robot = load_robot("bolt")
    actuators = HybridSystem(robot, "under").domains[0].actuators
    for settings in (EngineSettings(), EngineSettings(contact_timeconst=0.002, contact_dampratio=2.0)):
        engine = build_mujoco_robot(robot, actuators, 0.0, 0.0, settings)
        for geom in engine.contact_geoms.values():
            np.testing.assert_array_equal(engine.model.geom_solref[geom],
                                          [settings.contact_timeconst, settings.contact_dampratio])
