"""Visual geometry of the MuJoCo copy: a capsule from every body's parent origin to its origin.

hzd's URDFs carry no usable meshes (the generated ones none, Bolt's need its package
paths), so the animation shows the kinematic tree as a stick figure. The capsules have no
mass and do not collide (contype = conaffinity = 0): they change nothing in the physics.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: Capsule radius as a fraction of the mean link length.
RADIUS_FRACTION = 0.05
STICK_RGBA = (0.25, 0.45, 0.8, 1.0)


def add_stick_figure(spec: Any, mj: Any) -> None:
    """Add the massless, non-colliding capsules of the stick figure to ``spec`` (MjSpec)."""
    links = [(body.parent, np.asarray(body.pos, dtype=float)) for body in spec.bodies
             if body.parent is not None and body.parent.name != "world"]
    lengths = [float(np.linalg.norm(offset)) for _, offset in links if np.linalg.norm(offset) > 1e-6]
    if not lengths:
        return
    radius = RADIUS_FRACTION * float(np.mean(lengths))
    for parent, offset in links:
        if np.linalg.norm(offset) <= 1e-6:
            continue
        parent.add_geom(type=mj.mjtGeom.mjGEOM_CAPSULE, fromto=[0.0, 0.0, 0.0, *offset], size=[radius, 0.0, 0.0],
                        contype=0, conaffinity=0, density=0.0, group=1, rgba=list(STICK_RGBA))
