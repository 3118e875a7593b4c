"""Body points of a trial through a marker map (and a static calibration).

Each leg point (hip, knee, ankle, heel, toe) is the mean of its map markers when the
trial has all of them; a hip, knee or ankle whose markers the walking trial lacks is
carried by its segment's cluster from the static trial (hip and knee by the thigh
cluster, ankle by the shank cluster; :mod:`hzd_cli.human.clusters`). A regression hip
centre comes from the pelvis markers (:mod:`hzd_cli.human.hip_joint_centre`). Pelvis:
``asis`` is the ASIS midpoint, ``psis`` the PSIS midpoint or the sacral marker, and the
centre ``pelvis`` the mean of the four spines (or the midpoint of ``asis`` and the
sacral marker). Gaps are handled by :mod:`hzd_cli.human.gap_filling` first.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human import hip_joint_centre
from hzd_cli.human.clusters import StaticCalibration, fill_from_cluster, reconstruct
from hzd_cli.human.gap_filling import GapReport, interpolate_gaps, trim_to_seen
from hzd_cli.human.marker_map import MarkerMap
from hzd_cli.human.trials import MarkerTrial

#: Default longest gap that is interpolated, in [s].
MAX_GAP_S = 0.1
#: The pelvis centre must lie this far above each heel on average along lab Y, in [m].
MIN_PELVIS_HEIGHT_M = 0.3


@dataclass
class PointPlan:
    """Where each leg point comes from.

    Attributes:
        direct: Point (``"R.knee"``) -> its markers, read from the trial.
        carried: Point -> segment (``"R.thigh"``) whose cluster carries it.
    """

    direct: dict[str, tuple[str, ...]]
    carried: dict[str, str]

    def markers(self, marker_map: MarkerMap, calibration: StaticCalibration | None,
                trial: MarkerTrial) -> list[str]:
        """Every marker of the trial the points need (pelvis, direct points, carrying clusters)."""
        names = marker_map.pelvis_markers() + [m for ms in self.direct.values() for m in ms]
        if calibration is not None:
            for segment in set(self.carried.values()):
                names += [m for m in calibration.segments[segment].markers if m in trial.markers]
        return list(dict.fromkeys(names))


def plan_points(trial: MarkerTrial, marker_map: MarkerMap, calibration: StaticCalibration | None) -> PointPlan:
    """Decide for each leg point whether it is read or carried by a cluster.

    Raises:
        InputDataError: a map marker is missing and no cluster carries its point.
    """
    for marker in marker_map.pelvis_markers():
        _require(trial, marker_map, marker)
    carriers = calibration.carried_points() if calibration is not None else {}
    direct, carried = {}, {}
    for side, leg in marker_map.legs.items():
        for point, markers in leg.points().items():
            key = f"{side}.{point}"
            if all(m in trial.markers for m in markers):
                direct[key] = markers
            elif key in carriers:
                carried[key] = carriers[key]
            else:
                _require(trial, marker_map, next(m for m in markers if m not in trial.markers),
                         clustered=bool(leg.thigh_cluster or leg.shank_cluster))
    return PointPlan(direct, carried)


def body_points(trial: MarkerTrial, marker_map: MarkerMap, calibration: StaticCalibration | None = None,
                max_gap_s: float = MAX_GAP_S) -> tuple[dict[str, np.ndarray], MarkerTrial, GapReport]:
    """Body points of a trial.

    Args:
        trial: The walking trial (not changed).
        marker_map: The marker map.
        calibration: Static calibration of the clusters, if any.
        max_gap_s: Longest gap interpolated, in [s].

    Returns:
        Points ``"R.hip"``, ``"R.knee"``, ``"R.ankle"``, ``"R.heel"``, ``"R.toe"``, the same
        with ``"L."``, ``"asis"``, ``"psis"``, ``"pelvis"``, each shape (N', 3), [m], lab
        frame; the trial cut to the frames where they exist; what was filled.

    Raises:
        InputDataError: a marker is missing, a gap is too long, or lab Y is not vertical.
    """
    plan = plan_points(trial, marker_map, calibration)
    names = plan.markers(marker_map, calibration, trial)
    trial = replace(trial, markers={n: v.copy() for n, v in trial.markers.items()})
    trial, first, last = trim_to_seen(trial, names)
    report = GapReport(first, last)
    if calibration is not None:
        report.from_cluster = fill_from_cluster(calibration, trial)
    report.interpolated = interpolate_gaps(trial, names, max(1, int(round(max_gap_s * trial.rate))))
    points = {key: np.mean([trial.markers[m] for m in ms], axis=0) for key, ms in plan.direct.items()}
    for segment in sorted(set(plan.carried.values())):
        carried, _ = reconstruct(calibration, trial, segment)
        points.update({k: v for k, v in carried.items() if plan.carried.get(k) == segment})
    points.update(_pelvis_points(trial, marker_map))
    _check_vertical(trial, points)
    return points, trial, report


def _pelvis_points(trial: MarkerTrial, marker_map: MarkerMap) -> dict[str, np.ndarray]:
    """``asis``, ``psis``, ``pelvis`` and, for a regression, ``R.hip`` and ``L.hip``."""
    p = {k: trial.markers[m] for k, m in marker_map.pelvis.items()}
    out = {"asis": np.mean([p["right_asis"], p["left_asis"]], axis=0)}
    if "right_psis" in p:
        out["psis"] = np.mean([p["right_psis"], p["left_psis"]], axis=0)
        out["pelvis"] = np.mean([p["right_asis"], p["left_asis"], p["right_psis"], p["left_psis"]], axis=0)
    else:
        out["psis"] = p["sacrum"]
        out["pelvis"] = 0.5 * (out["asis"] + p["sacrum"])
    if marker_map.hip_centre != "markers":
        hips = hip_joint_centre.hip_centres(marker_map.hip_centre, p["right_asis"], p["left_asis"], out["psis"])
        out.update({f"{side}.hip": xyz for side, xyz in hips.items()})
    return out


def _require(trial: MarkerTrial, marker_map: MarkerMap, marker: str, clustered: bool = False) -> None:
    if marker in trial.markers:
        return
    hint = ("pass the standing trial with --static so that the leg's clusters carry this point" if clustered
            else "name the trial's own markers in a marker map (--markers FILE.yaml, docs/formats.md)")
    raise InputDataError(f"marker '{marker}' is missing (marker map {marker_map.name}, key "
                         f"{marker_map.key_of(marker)})", file=trial.path, column=marker, hint=hint)


def _check_vertical(trial: MarkerTrial, points: dict[str, np.ndarray]) -> None:
    for side in ("R", "L"):
        height = float(np.mean(points["pelvis"][:, 1] - points[f"{side}.heel"][:, 1]))
        if height < MIN_PELVIS_HEIGHT_M:
            raise InputDataError(f"lab Y is not vertical: the pelvis is {height:.2f} m above the {side} heel "
                                 "along it", file=trial.path,
                                 hint="a C3D's vertical axis is read from POINT:Y_SCREEN; give it with "
                                      "--vertical-axis")
