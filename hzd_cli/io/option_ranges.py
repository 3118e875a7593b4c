"""The allowed range of every numeric option, one table for every command, YAML file and flag.

An option has the same meaning, and so the same range, wherever it appears
(``epsilon`` of optimize, simulate and stability; ``rate`` of export-trajectory,
validate and slip...). :func:`hzd_cli.io.config.coerce` checks each number against
:data:`RANGES` where it enters, from a YAML file or a flag, and refuses NaN and
infinity for every option, so a stage never sees a value outside its range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Range:
    """An interval of allowed values; ``None`` for an open end.

    Attributes:
        low: Smallest allowed value (or bound).
        high: Largest allowed value (or bound).
        low_open: ``low`` itself is not allowed (``> low`` instead of ``>= low``).
        high_open: ``high`` itself is not allowed.
    """

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def contains(self, value: float) -> bool:
        """True iff ``value`` is a finite number inside the interval."""
        if not math.isfinite(value):
            return False
        if self.low is not None and (value <= self.low if self.low_open else value < self.low):
            return False
        return not (self.high is not None and (value >= self.high if self.high_open else value > self.high))

    def __str__(self) -> str:
        low = None if self.low is None else f"{'>' if self.low_open else '>='} {self.low:g}"
        high = None if self.high is None else f"{'<' if self.high_open else '<='} {self.high:g}"
        if low and high:
            return f"{low} and {high}"
        return low or high or "finite"


def above(low: float, high: float | None = None) -> Range:
    """Values strictly above ``low`` (and at most ``high``)."""
    return Range(low, high, low_open=True)


def at_least(low: float, high: float | None = None) -> Range:
    """Values from ``low`` on (up to ``high``)."""
    return Range(low, high)


#: Walking is impossible above Froude number 1 (v^2 > g L): about 3 m/s for legs up to 0.92 m.
MAX_WALKING_SPEED = 3.0

#: Option name (underscores) -> allowed range; every int or float option of a stage is here
#: (tests/io/test_option_ranges.py checks that none is missing).
RANGES: dict[str, Range] = {
    # prepare-data
    "max_gap": at_least(0.0, 10.0),
    "thigh_length": Range(0.1, 1.5, low_open=True, high_open=True),
    "calf_length": Range(0.1, 1.5, low_open=True, high_open=True),
    "mass": above(0.0, 1000.0),
    "height": Range(0.5, 2.5, low_open=True, high_open=True),
    "cutoff_hz": above(0.0, 1000.0),
    "samples": at_least(21, 10_000),
    "force_threshold": above(0.0),
    "toe_clearance": above(0.0, 1.0),
    "foot_rate_threshold": above(0.0),
    # fit, optimize, reproduce, sweep
    "seed": at_least(0, 2**32 - 1),
    "starts": at_least(1, 1000),
    "max_step_time": above(0.0, 10.0),
    "speed": above(0.0, MAX_WALKING_SPEED),
    "step_length": above(0.0, 2.0),
    "epsilon": above(0.0, 1e6),
    "sigma": at_least(0.0),
    "h_max": above(0.0, 1.0),
    "min_step_length": at_least(0.0, 2.0),
    "max_iterations": at_least(0),
    "restore_evaluations": at_least(1),
    "workers": at_least(1, 1024),
    "strike_speed": above(0.0),
    "max_eigenvalue": Range(0.0, 1.0, low_open=True, high_open=True),
    # simulate, stability, validate, export-trajectory
    "steps": at_least(1, 10_000),
    "verify_steps": at_least(1, 10_000),
    "step": above(0.0, 0.1),
    "rtol": above(0.0, 1.0),
    "atol": above(0.0, 1.0),
    "kp": above(0.0),
    "kd": at_least(0.0),
    "rate": at_least(10.0, 1e5),
    "slip_limit": above(0.0),
    "stride_tolerance": above(0.0),
    "contact_timeconst": above(0.0),
    "contact_dampratio": above(0.0),
    # slip
    "stiffness": above(0.0),
    "rest_length": above(0.0, 10.0),
    "touchdown_angle": Range(0.0, 90.0, low_open=True, high_open=True),
    "angle_min": Range(0.0, 90.0, low_open=True, high_open=True),
    "angle_max": Range(0.0, 90.0, low_open=True, high_open=True),
    "angle_step": above(0.0, 90.0),
    "energy": above(0.0),
    "fd_step": above(0.0, 0.1),
    # figures, library
    "dpi": at_least(20, 1200),
}


#: Options of NAME=NUMBER items (``--perturb left_thigh=1e-3``, ``--scale-link torso=1.1``) -> range of NUMBER.
ASSIGNMENT_RANGES: dict[str, Range] = {
    "perturb": Range(-1.0, 1.0),
    "scale_link": above(0.0, 100.0),
}


def assigned_number(item: str, allowed: Range) -> tuple[str, float] | str:
    """(NAME, NUMBER) of a ``NAME=NUMBER`` item, or the reason it is not one with NUMBER in ``allowed``."""
    name, _, text = item.partition("=")
    try:
        value = float(text)
    except ValueError:
        return "is not NAME=NUMBER"
    if not name:
        return "is not NAME=NUMBER"
    if not allowed.contains(value):
        return f"has a number out of range: must be {allowed}"
    return name, value


def range_of(name: str) -> Range:
    """The declared range of option ``name`` (underscores); a KeyError names an undeclared one."""
    return RANGES[name]
