"""The one import of MuJoCo, with the offscreen OpenGL backend chosen before it.

MuJoCo picks its OpenGL backend from ``MUJOCO_GL`` when it is first imported; without a
screen only ``egl`` or ``osmesa`` can render, so ``egl`` is the default here (set
``MUJOCO_GL`` yourself to choose another). Physics needs no OpenGL at all.
"""

from __future__ import annotations

import os
from types import ModuleType

from hzd_cli.errors import EngineError

os.environ.setdefault("MUJOCO_GL", "egl")


def mujoco_module() -> ModuleType:
    """The ``mujoco`` package, or an :class:`EngineError` that says how to install it."""
    try:
        import mujoco
    except ImportError as error:
        raise EngineError(f"MuJoCo cannot be imported ({error})", engine="mujoco",
                          hint="pip install 'mujoco>=4.2,<5' (PyPI, Apache-2.0)") from error
    return mujoco
