"""Segment pitches as atan2 jets of their two points, exactly as the human's come from two markers.

Legs (``segments``: upper, lower point) are pitched from the downward vertical,
phi = atan2(x_lower - x_upper, z_upper - z_lower); feet (``feet``: heel, toe) from the forward
horizontal, phi = atan2(z_toe - z_heel, x_toe - x_heel); both counter-clockwise positive seen
with x to the right and z up (docs/robots.md, Conventions).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


class SegmentPitches:
    """The pitch jets of a kinematics class, cached per segment.

    A mixin: the class provides ``robot``, ``point(name) -> (x, z)`` jets, an empty dict
    ``_pitches`` per state and ``_atan2``, the atan2 of its jet type.
    """

    robot: Any
    _pitches: dict[str, Any]
    _atan2: Callable[[Any, Any], Any]

    def point(self, name: str) -> tuple[Any, Any]:
        raise NotImplementedError

    def pitch(self, segment: str) -> Any:
        """Pitch jet of a segment [rad]: legs from the downward vertical, feet from the horizontal."""
        cached = self._pitches.get(segment)
        if cached is None:
            cached = self._pitches[segment] = self._pitch(segment)
        return cached

    def _pitch(self, segment: str) -> Any:
        desc = self.robot.description
        if segment in desc.segments:
            upper, lower = desc.segments[segment]
            ux, uz = self.point(upper)
            lx, lz = self.point(lower)
            return self._atan2(lx - ux, uz - lz)
        if segment in desc.feet:
            heel, toe = desc.feet[segment]
            hx, hz = self.point(heel)
            tx, tz = self.point(toe)
            return self._atan2(tz - hz, tx - hx)
        raise KeyError(f"robot '{self.robot.name}' defines no segment '{segment}'")
