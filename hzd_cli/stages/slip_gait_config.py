"""Options of ``hzd slip``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting

#: ATRIAS series-spring stiffness [N m/rad] (robots/atrias/README.md, [S] k_leg_spring).
ATRIAS_SPRING = 4118.3
#: Rest length of the ATRIAS-like SLIP [m].
ATRIAS_REST_LENGTH = 0.9
#: Radial stiffness of the ATRIAS leg at that length [N/m]: 2 K / (1 - L^2) (derived in hzd_cli.stages.slip_gait's docstring).
ATRIAS_STIFFNESS = round(2.0 * ATRIAS_SPRING / (1.0 - ATRIAS_REST_LENGTH ** 2), 1)
#: Total mass of ATRIAS [kg] (robots/atrias/README.md).
ATRIAS_MASS = 58.1876
#: Touch-down angle [deg] and mean speed [m/s] used when neither is searched nor given.
DEFAULT_TOUCHDOWN_ANGLE = 74.0
DEFAULT_SPEED = 0.9


@dataclass
class SlipConfig:
    """Options of ``hzd slip``."""

    mass: float = setting(ATRIAS_MASS, "Point mass m [kg] (default: ATRIAS's total mass).")
    stiffness: float = setting(ATRIAS_STIFFNESS, "Leg stiffness k [N/m] (default: ATRIAS's leg at 0.9 m, "
                               "2 K / (1 - L^2) from its 4118.3 N m/rad series springs).")
    rest_length: float = setting(ATRIAS_REST_LENGTH, "Leg rest length r0 [m].")
    touchdown_angle: float | None = setting(None, f"Touch-down angle alpha_TD of the swing leg to the ground [deg], "
                                            f"in (0, 90) [default: {DEFAULT_TOUCHDOWN_ANGLE:g} unless --search].")
    search: bool = setting(False, "Search the touch-down angle over --angle-min..--angle-max and keep the most "
                           "stable gait.")
    angle_min: float = setting(65.0, "Smallest touch-down angle of the search [deg].")
    angle_max: float = setting(80.0, "Largest touch-down angle of the search [deg].")
    angle_step: float = setting(1.0, "Step of the search grid [deg].")
    energy: float | None = setting(None, "Total energy E of the gait [J] (give this or --speed).")
    speed: float | None = setting(None, f"Mean forward speed of the gait, step length / step time [m/s] "
                                  f"[default: {DEFAULT_SPEED:g} unless --energy].")
    rate: float = setting(1000.0, "Sampling rate of the centre-of-mass trajectory [Hz].")
    fd_step: float = setting(1e-6, "Central-difference step of the return-map Jacobian [m, m/s].")
    verify_steps: int = setting(12, "Steps of the perturbed walk that checks the eigenvalues.")
    allow_unstable: bool = setting(False, "Write the gait even if it is unstable (default: that is an error).")
    output: Path | None = setting(None, "Artifact to write [default: out/slip.h5].", short="-o", metavar="FILE")
