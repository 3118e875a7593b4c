"""The kneed biped (Ames 2011): states with the stance foot pinned, and edited copies of its files."""

from __future__ import annotations

import numpy as np
import yaml

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import ROBOTS_DIR
from hzd_cli.model.dynamics.contact_dynamics import contact_constraints
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.robot.kneed_biped import kneed_biped_urdf


def pinned_state(robot, joints, rates):
    """A state with the stance foot at the origin and at rest (base from the joint angles)."""
    q = robot.configuration(joints)
    q[:2] -= robot.point_position(q, "stance_ankle")
    v = np.zeros(robot.nv)
    v[2:] = rates
    J, *_ = contact_constraints(RobotKinematics(robot, q, v), ("stance_foot",))
    v[:2] = -np.linalg.solve(J[:, :2], J[:, 2:] @ v[2:])
    return q, v


JOINTS = {"left_thigh_pitch": 0.25, "left_knee": 0.3, "right_thigh_pitch": -0.4, "right_knee": 0.6}


def robot_files(tmp_path, edit=None, urdf_edit=None):
    """A copy of the kneed biped as a URDF file plus YAML, with optional edits."""
    urdf = kneed_biped_urdf(published_parameters("ames_s1"))
    if urdf_edit:
        urdf = urdf_edit(urdf)
    (tmp_path / "biped.urdf").write_text(urdf)
    desc = yaml.safe_load((ROBOTS_DIR / "kneed_biped" / "robot.yaml").read_text())
    desc["urdf"] = {"file": "biped.urdf"}
    if edit:
        edit(desc)
    path = tmp_path / "biped.yaml"
    path.write_text(yaml.safe_dump(desc))
    return path
