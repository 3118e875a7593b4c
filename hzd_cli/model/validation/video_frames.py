"""Offscreen frames of a replay, drawn by MuJoCo's renderer (no file is written here).

Rendering needs an OpenGL library that pip cannot install: EGL (``MUJOCO_GL=egl``, the
default here; Debian packages ``libegl1`` and ``libegl-mesa0``) or OSMesa
(``MUJOCO_GL=osmesa``, ``libosmesa6``). Without one, :func:`check_rendering` raises one
:class:`~hzd_cli.errors.EngineError` that says so, before anything runs.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from hzd_cli.errors import EngineError
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.mujoco_model import MujocoRobot

#: Frame size [pixels] (within MuJoCo's default offscreen buffer of 640 x 480).
WIDTH, HEIGHT = 640, 360
RENDERING_HINT = ("install an offscreen OpenGL library: EGL (Debian: apt-get install libegl1 libegl-mesa0; "
                  "MUJOCO_GL=egl) or OSMesa (apt-get install libosmesa6; MUJOCO_GL=osmesa)")


def _renderer(engine: MujocoRobot) -> Any:
    mj = mujoco_module()
    try:
        return mj.Renderer(engine.model, HEIGHT, WIDTH)
    except Exception as error:  # ImportError, RuntimeError or mujoco.FatalError, by backend
        backend = os.environ.get("MUJOCO_GL", "")
        raise EngineError(f"cannot render offscreen with MUJOCO_GL={backend!r} ({error})", engine="mujoco",
                          hint=RENDERING_HINT) from error


def check_rendering(engine: MujocoRobot) -> None:
    """Raise :class:`EngineError` now if frames cannot be rendered."""
    _renderer(engine).close()


def render_frames(engine: MujocoRobot, t: np.ndarray, q: np.ndarray, fps: float) -> list[np.ndarray]:
    """Frames (HEIGHT, WIDTH, 3) uint8 at ``fps`` [1/s] of the states q (N, nq) at times t (N,) [s],
    seen from the side (x to the right), the camera following the base and framing the robot's
    height at the first state."""
    mj = mujoco_module()
    renderer = _renderer(engine)
    data = engine.new_data()
    data.qpos[engine.qpos] = q[0]
    mj.mj_kinematics(engine.model, data)
    span = 1.15 * float(np.max(data.xpos[1:, 2]))
    camera = mj.MjvCamera()
    camera.type = mj.mjtCamera.mjCAMERA_FREE
    camera.azimuth, camera.elevation, camera.distance = 90.0, -5.0, 1.9 * span
    x = engine.robot.coordinate_index("base_x")
    frames = []
    try:
        for time in np.arange(t[0], t[-1], 1.0 / fps):
            k = min(int(np.searchsorted(t, time)), len(t) - 1)
            data.qpos[engine.qpos] = q[k]
            mj.mj_kinematics(engine.model, data)
            camera.lookat[:] = [q[k, x], 0.0, 0.5 * span]
            renderer.update_scene(data, camera)
            frames.append(renderer.render().copy())
    finally:
        renderer.close()
    return frames
