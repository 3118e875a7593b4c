"""``hzd --version``: the versions of hzd and of the libraries its numbers depend on.

Read from the installed distributions' metadata (``importlib.metadata``), so that no library is
imported and the command stays fast.
"""

from __future__ import annotations

import platform
import re

from hzd_cli import __version__

#: Distributions reported, in order (``pin`` is Pinocchio's distribution).
LIBRARIES = ("numpy", "scipy", "pin", "casadi", "mujoco")


def distribution_version(name: str) -> str:
    """Installed version of distribution ``name``, or ``"not installed"``."""
    from importlib import metadata  # here: importing it costs ~50 ms that every other command would pay

    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def ipopt_version() -> str:
    """Version of the IPOPT bundled with casadi (its ``IpoptConfig.h``), or ``"unknown"``."""
    from importlib import metadata

    try:
        header = metadata.distribution("casadi").locate_file("casadi/include/coin-or/IpoptConfig.h")
        found = re.search(r'#define IPOPT_VERSION "([^"]+)"', open(header, encoding="utf-8").read())
    except (metadata.PackageNotFoundError, OSError):
        return "unknown"
    return found.group(1) if found else "unknown"


def version_text() -> str:
    """The lines ``hzd --version`` prints: hzd, Python, then one line per library."""
    lines = [f"hzd {__version__}", f"python {platform.python_version()}"]
    for name in LIBRARIES:
        version = distribution_version(name)
        if name == "casadi":
            version += f" (IPOPT {ipopt_version()})"
        lines.append(f"{name} {version}")
    return "\n".join(lines)
