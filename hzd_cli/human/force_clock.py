"""A force trial on the clock of its marker trial.

Sample times are shifted by the difference of the two files' ``start`` times, samples
before the first marker frame are dropped, and a force trial that does not cover the
marker trial (to :data:`COVERAGE_FRAMES` marker frames at either end) is refused.
"""

from __future__ import annotations

from dataclasses import replace

from hzd_cli.errors import InputDataError
from hzd_cli.human.trials import ForceTrial, MarkerTrial

#: A force file may start or end this many marker frames inside the marker trial.
COVERAGE_FRAMES = 2


def on_marker_clock(forces: ForceTrial, markers: MarkerTrial) -> ForceTrial:
    """Shift a force trial onto the marker trial's time axis (see module docstring).

    Raises:
        InputDataError: the forces start later or end earlier than the marker trial.
    """
    time = forces.time + (forces.start - markers.start)
    frame = 1.0 / markers.rate
    if time[0] > COVERAGE_FRAMES * frame or time[-1] < markers.time[-1] - COVERAGE_FRAMES * frame:
        raise InputDataError(f"covers {forces.start + forces.time[0]:.3f}-{forces.start + forces.time[-1]:.3f} s, "
                             f"its marker trial {markers.path.name} {markers.start:.3f}-"
                             f"{markers.start + markers.time[-1]:.3f} s", file=forces.path,
                             hint="pass the force file recorded together with the trial")
    keep = time >= -0.5 / forces.rate
    return replace(forces, time=time[keep], vertical=forces.vertical[keep], start=markers.start)
