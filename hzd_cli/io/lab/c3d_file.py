"""C3D files (Vicon, Qualisys, Motion Analysis ...) through the ezc3d library.

ezc3d (pyomeca, MIT licence, wheels on PyPI) reads every C3D variant (Intel, DEC, MIPS;
integer or float storage, POINT:SCALE) and turns FORCE_PLATFORM parameters and analog
channels into forces in the lab frame. This module keeps what the stage needs:

* markers: POINT:LABELS (a label used twice is named by its POINT:DESCRIPTIONS entry
  instead), positions scaled by POINT:UNITS (mm, cm or m) to [m]; a point that is NaN
  or exactly (0, 0, 0) is unseen; markers never seen are dropped;
* time: frames at POINT:RATE, ``start`` = first frame / rate (the header's first frame);
* lab frame: rotated so that the vertical axis becomes Y, the convention of every reader
  here; the vertical axis is POINT:Y_SCREEN (``+Z`` in most labs; the axis pointing up
  on the screen) or, without it, +Z;
* force plates: the vertical component of each plate's force at ANALOG:RATE, signed so
  that a loaded plate reads positive (manufacturers differ in whether they store the
  action or the reaction).

:func:`write_c3d` writes markers and type-2 force plates (used to ship C3D versions of
public trials, ``data/scripts/write_c3d_samples.py``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.lab_axes import parse_axis, to_y_up
from hzd_cli.human.trials import ForceTrial, MarkerTrial

_UNITS = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}


def read_c3d_markers(path: Path, vertical: str | None = None) -> MarkerTrial:
    """Read the markers of a C3D file (see module docstring).

    Args:
        path: The file.
        vertical: Vertical axis of the file, ``"X"``, ``"Y"``, ``"Z"`` or with a sign
            (``"-Y"``); None reads POINT:Y_SCREEN.

    Raises:
        InputDataError: not a C3D file, a unit that is not a length, no rate, or a
            label used twice without distinct descriptions.
    """
    c3d = _open(path, plates=False)
    point = c3d["parameters"]["POINT"]
    scale = _length_scale(path, point)
    rate = _rate(path, point, c3d["header"]["points"]["frame_rate"])
    names = _marker_names(path, point)
    up = _vertical(path, point, vertical)
    xyz = np.asarray(c3d["data"]["points"][:3], dtype=float)
    markers = {}
    for k, name in enumerate(names):
        values = to_y_up(xyz[:, k, :].T * scale, up)
        values[np.all(values == 0.0, axis=1) | np.isnan(values).any(axis=1)] = np.nan
        if not np.isnan(values).all():
            markers[name] = values
    frames = xyz.shape[2]
    first = int(c3d["header"]["points"]["first_frame"])
    return MarkerTrial(path, np.arange(frames) / rate, rate, markers, first_line=0, start=first / rate)


def read_c3d_forces(path: Path, vertical: str | None = None) -> ForceTrial | None:
    """The vertical force of each plate of a C3D file, or None if it has no plates.

    Raises:
        InputDataError: the plates cannot be read, or their force unit is not N.
    """
    c3d = _open(path, plates=True)
    platforms = c3d["data"].get("platform", [])
    if not platforms:
        return None
    up = _vertical(path, c3d["parameters"]["POINT"], vertical)
    columns = []
    for k, plate in enumerate(platforms, start=1):
        if plate["unit_force"] != "N":
            raise InputDataError(f"force plate {k} is in {plate['unit_force']!r}, expected N", file=path,
                                 column="FORCE_PLATFORM")
        vertical_force = to_y_up(np.asarray(plate["force"], dtype=float).T, up)[:, 1]
        peak = vertical_force[np.argmax(np.abs(vertical_force))] if vertical_force.size else 1.0
        columns.append(vertical_force if peak >= 0 else -vertical_force)
    rate = float(c3d["header"]["analogs"]["frame_rate"])
    samples = len(columns[0])
    first = int(c3d["header"]["points"]["first_frame"])
    point_rate = _rate(path, c3d["parameters"]["POINT"], c3d["header"]["points"]["frame_rate"])
    return ForceTrial(path, np.arange(samples) / rate, rate, np.column_stack(columns),
                      [str(k) for k in range(1, len(columns) + 1)], start=first / point_rate)


def write_c3d(path: Path, rate: float, markers: dict[str, np.ndarray], plates: Sequence[dict[str, np.ndarray]] = (),
              analog_rate: float | None = None) -> None:
    """Write markers (and type-2 force plates) to a C3D file, lab frame Z up, in mm.

    Args:
        path: The file to write.
        rate: Frame rate in [Hz].
        markers: Name -> positions, shape (N, 3), [m], lab frame Y up (this package's
            convention); NaN for unseen frames.
        plates: Per plate ``{"force": (M, 3) [N], "cop": (M, 3) [m], "corners": (4, 3) [m]}``
            in the same Y-up lab frame, the force the ground exerts on the foot.
        analog_rate: Sample rate of the plates in [Hz], an integer multiple of ``rate``.
    """
    import ezc3d

    c3d = ezc3d.c3d()
    names = list(markers)
    frames = len(next(iter(markers.values())))
    points = np.ones((4, len(names), frames))
    for k, name in enumerate(names):
        points[:3, k, :] = 1e3 * _y_up_to_z_up(markers[name]).T
    c3d["parameters"]["POINT"]["RATE"]["value"] = [rate]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = names
    c3d["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    c3d.add_parameter("POINT", "X_SCREEN", ["+X"])
    c3d.add_parameter("POINT", "Y_SCREEN", ["+Z"])
    c3d["data"]["points"] = points
    if plates:
        _add_plates(c3d, list(plates), analog_rate or rate)
    c3d.write(str(path))


def _add_plates(c3d: Any, plates: list[dict[str, np.ndarray]], analog_rate: float) -> None:
    """Type-2 plates whose axes are the Z-up lab axes: channels Fx Fy Fz Mx My Mz, the
    moments about the plate centre (M = (COP - centre) x F, COP on the plate surface)."""
    channels, corners, origins, labels = [], [], [], []
    for k, plate in enumerate(plates, start=1):
        force = _y_up_to_z_up(plate["force"])
        corner = _y_up_to_z_up(plate["corners"]) * 1e3
        centre = corner.mean(axis=0)
        arm = _y_up_to_z_up(plate["cop"]) * 1e3 - centre
        moment = np.cross(arm, force)
        channels += [force[:, 0], force[:, 1], force[:, 2], moment[:, 0], moment[:, 1], moment[:, 2]]
        labels += [f"{q}{k}" for q in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")]
        corners.append(corner.T)
        origins.append(np.zeros(3))
    c3d["parameters"]["ANALOG"]["RATE"]["value"] = [analog_rate]
    c3d["parameters"]["ANALOG"]["LABELS"]["value"] = labels
    c3d["parameters"]["ANALOG"]["UNITS"]["value"] = ["N", "N", "N", "Nmm", "Nmm", "Nmm"] * len(plates)
    c3d["data"]["analogs"] = np.array(channels)[None, :, :]
    n = len(plates)
    _int_parameter(c3d, "USED", np.array([n]))
    _int_parameter(c3d, "TYPE", np.full(n, 2))
    _int_parameter(c3d, "ZERO", np.array([1, 0]))
    _int_parameter(c3d, "CHANNEL", np.arange(1, 6 * n + 1).reshape(n, 6).T)
    c3d.add_parameter("FORCE_PLATFORM", "CORNERS", np.stack(corners, axis=2))
    c3d.add_parameter("FORCE_PLATFORM", "ORIGIN", np.stack(origins, axis=1))


def _int_parameter(c3d: Any, name: str, value: np.ndarray) -> None:
    """A FORCE_PLATFORM parameter stored as INT, as the C3D standard (and ezc3d's reader) wants."""
    from ezc3d import ezc3d as swig

    c3d.add_parameter("FORCE_PLATFORM", name, value.astype(float))
    entry = c3d["parameters"]["FORCE_PLATFORM"][name]
    entry["type"], entry["value"] = swig.INT, value.astype(int)


def _y_up_to_z_up(xyz: np.ndarray) -> np.ndarray:
    """Inverse of :func:`~hzd_cli.human.lab_axes.to_y_up` for a +Z vertical: (x, y, z) -> (z, x, y), shape (N, 3)."""
    return np.roll(xyz, 1, axis=1)


def _open(path: Path, plates: bool) -> Any:
    if not path.is_file():
        raise InputDataError("no such file", file=path, hint="check the path of the trial")
    import ezc3d

    try:
        return ezc3d.c3d(str(path), extract_forceplat_data=plates)
    except (OSError, RuntimeError, ValueError, IndexError) as error:
        what = "its force plates cannot be read" if plates else "not a readable C3D file"
        raise InputDataError(f"{what} ({error})", file=path,
                             hint="export the trial again as C3D from the motion-capture software") from error


def _vertical(path: Path, point: dict[str, Any], vertical: str | None) -> tuple[int, float]:
    """The vertical axis: ``vertical`` if given, else POINT:Y_SCREEN, else +Z."""
    if vertical:
        return parse_axis(vertical, path)
    return parse_axis(str(_value(point, "Y_SCREEN", ["+Z"])[0]) or "+Z", path, "POINT:Y_SCREEN")


def _value(group: dict[str, Any], key: str, default: Any) -> Any:
    entry = group.get(key)
    value = entry["value"] if entry is not None else default
    return value if len(value) else default


def _length_scale(path: Path, point: dict[str, Any]) -> float:
    unit = str(_value(point, "UNITS", ["mm"])[0]).strip()
    if unit.lower() not in _UNITS:
        raise InputDataError(f"POINT:UNITS is {unit!r}, not a length", file=path, column="POINT:UNITS",
                             hint=f"marker positions must be in {', '.join(_UNITS)}")
    return _UNITS[unit.lower()]


def _rate(path: Path, point: dict[str, Any], header_rate: float) -> float:
    rate = float(np.ravel(_value(point, "RATE", [header_rate]))[0])
    if not rate > 0:
        raise InputDataError(f"POINT:RATE is {rate:g}, not a frame rate", file=path, column="POINT:RATE")
    return rate


def _marker_names(path: Path, point: dict[str, Any]) -> list[str]:
    """POINT:LABELS (and LABELS2, ...), a repeated label replaced by its description."""
    labels, descriptions = [], []
    for suffix in ("", "2", "3", "4"):
        labels += [str(s).strip() for s in _value(point, f"LABELS{suffix}", [])]
        descriptions += [str(s).strip() for s in _value(point, f"DESCRIPTIONS{suffix}", [])]
    descriptions += [""] * (len(labels) - len(descriptions))
    names = []
    for label, description in zip(labels, descriptions):
        repeated = labels.count(label) > 1
        if repeated and (not description or descriptions.count(description) > 1 or description in labels):
            raise InputDataError(f"the label '{label}' names {labels.count(label)} points and their "
                                 "POINT:DESCRIPTIONS do not tell them apart", file=path, column="POINT:LABELS",
                                 hint="give every marker its own label in the lab software")
        names.append(description if repeated else label)
    return names
