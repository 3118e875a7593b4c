"""Marker clusters: least-squares rigid fits and the static calibration of joint points.

A cluster is three or more markers on one segment (thigh or shank) that move as one
rigid body. In the standing (static) trial the joint points are known from their own
markers (e.g. the knee as the midpoint of the epicondyle markers); each is stored with
the cluster's marker positions as the segment's reference. In a walking trial without
those joint markers, each frame's rigid motion of the reference onto the observed
cluster, R and d minimizing sum_i |R a_i + d - b_i|^2 over the seen markers (at least
three), carries the joint points along: p(t) = R(t) p_static + d(t).

The fit is Soderkvist and Wedin 1993, "Determining the movements of the skeleton using
well-configured markers", J Biomech 26(12):1473-1477: with a-bar, b-bar the centroids and
C = sum_i (b_i - b-bar)(a_i - a-bar)^T = U S V^T, R = U diag(1, 1, det(U V^T)) V^T and
d = b-bar - R a-bar.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError
from hzd_cli.human.marker_map import MIN_CLUSTER_MARKERS, MarkerMap
from hzd_cli.human.trials import MarkerTrial

#: Smallest second singular value of a centred cluster in [m]: below it the markers are
#: nearly on one line and the rotation about that line is undetermined.
MIN_SPREAD_M = 0.005
#: Which joint points each segment's cluster carries.
SEGMENT_POINTS = {"thigh": ("hip", "knee"), "shank": ("ankle",)}


@dataclass
class SegmentCalibration:
    """One segment's cluster in the static trial.

    Attributes:
        markers: The cluster's marker names, length M.
        reference: Their mean static positions, shape (M, 3), [m].
        points: Joint point (``"R.knee"``) -> its static position, shape (3,), [m].
    """

    markers: tuple[str, ...]
    reference: np.ndarray
    points: dict[str, np.ndarray]


@dataclass
class StaticCalibration:
    """The static trial's clusters.

    Attributes:
        path: The static trial.
        segments: ``"R.thigh"``, ``"R.shank"``, ... -> :class:`SegmentCalibration`.
    """

    path: Path
    segments: dict[str, SegmentCalibration]

    def carried_points(self) -> dict[str, str]:
        """Joint point -> the segment whose cluster carries it."""
        return {point: seg for seg, cal in self.segments.items() for point in cal.points}


def rigid_fit(reference: np.ndarray, observed: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Soderkvist-Wedin least-squares rigid motion of a reference onto each frame.

    Args:
        reference: Marker positions a_i, shape (M, 3), [m].
        observed: Marker positions b_i per frame, shape (N, M, 3), [m], NaN where unseen.

    Returns:
        R, shape (N, 3, 3); d, shape (N, 3), [m]; RMS residual per frame, shape (N,), [m].
        Frames with fewer than three seen markers get NaN.
    """
    n = observed.shape[0]
    rotations, shifts, rms = np.full((n, 3, 3), np.nan), np.full((n, 3), np.nan), np.full(n, np.nan)
    seen = ~np.isnan(observed).any(axis=2)
    for mask in {tuple(row) for row in seen}:
        keep = np.array(mask)
        if keep.sum() < MIN_CLUSTER_MARKERS:
            continue
        frames = np.flatnonzero((seen == keep).all(axis=1))
        a, b = reference[keep], observed[frames][:, keep]
        a_bar, b_bar = a.mean(axis=0), b.mean(axis=1)
        c = np.einsum("nmi,mj->nij", b - b_bar[:, None], a - a_bar)
        u, _, vt = np.linalg.svd(c)
        flip = np.ones((len(frames), 3))
        flip[:, 2] = np.linalg.det(u @ vt)
        r = np.einsum("nij,nj,njk->nik", u, flip, vt)
        d = b_bar - r @ a_bar
        residual = b - (np.einsum("nij,mj->nmi", r, a) + d[:, None])
        rotations[frames], shifts[frames] = r, d
        rms[frames] = np.sqrt(np.mean(np.sum(residual ** 2, axis=2), axis=1))
    return rotations, shifts, rms


def calibrate(static: MarkerTrial, marker_map: MarkerMap) -> StaticCalibration:
    """The clusters and joint points of the static trial (mean over its frames).

    Raises:
        InputDataError: a cluster or joint marker is not in the static trial, or a
            cluster's markers lie nearly on one line.
    """
    segments = {}
    for side, leg in marker_map.legs.items():
        for segment, cluster in (("thigh", leg.thigh_cluster), ("shank", leg.shank_cluster)):
            if not cluster:
                continue
            reference = np.array([_static_mean(static, m, marker_map) for m in cluster])
            _check_spread(static.path, reference, cluster)
            points = {f"{side}.{p}": np.mean([_static_mean(static, m, marker_map) for m in markers], axis=0)
                      for p, markers in leg.points().items() if p in SEGMENT_POINTS[segment]}
            segments[f"{side}.{segment}"] = SegmentCalibration(cluster, reference, points)
    if not segments:
        raise InputDataError("--static needs thigh_cluster / shank_cluster keys in the marker map",
                             file=static.path, hint=f"marker map {marker_map.source} has no cluster")
    return StaticCalibration(static.path, segments)


def reconstruct(calibration: StaticCalibration, trial: MarkerTrial, segment: str) -> tuple[dict[str, np.ndarray],
                                                                                          np.ndarray]:
    """The joint points a segment's cluster carries, in every frame of a trial.

    Returns:
        Point -> positions, shape (N, 3), [m] (NaN where fewer than three cluster markers
        are seen), and the fit's RMS residual per frame, shape (N,), [m].
    """
    cal = calibration.segments[segment]
    r, d, rms = rigid_fit(cal.reference, cluster_positions(trial, cal.markers))
    points = {name: np.einsum("nij,j->ni", r, p) + d for name, p in cal.points.items()}
    return points, rms


def fill_from_cluster(calibration: StaticCalibration, trial: MarkerTrial) -> dict[str, int]:
    """Fill each cluster marker's unseen frames from the other markers of its cluster.

    A frame is filled when at least three other markers of the cluster are seen: the
    marker is put where the rigid fit of the static cluster onto them puts it. Changes
    ``trial.markers`` in place.

    Returns:
        Marker -> number of frames filled.
    """
    filled = {}
    for cal in calibration.segments.values():
        observed = cluster_positions(trial, cal.markers)
        r, d, _ = rigid_fit(cal.reference, observed)
        for k, name in enumerate(cal.markers):
            fill = np.isnan(observed[:, k]).any(axis=1) & ~np.isnan(d).any(axis=1)
            if fill.any() and name in trial.markers:
                trial.markers[name][fill] = np.einsum("nij,j->ni", r[fill], cal.reference[k]) + d[fill]
                filled[name] = int(fill.sum())
    return filled


def cluster_positions(trial: MarkerTrial, markers: tuple[str, ...]) -> np.ndarray:
    """Positions of the cluster markers, shape (N, M, 3), [m]; NaN for a marker absent from the trial.

    Raises:
        InputDataError: none of the cluster's markers is in the trial.
    """
    if not any(m in trial.markers for m in markers):
        raise InputDataError(f"none of the cluster markers {', '.join(markers)} is in the trial",
                             file=trial.path, hint="a walking trial without joint markers needs its clusters")
    blank = np.full((trial.frames, 3), np.nan)
    return np.stack([trial.markers.get(m, blank) for m in markers], axis=1)


def _static_mean(static: MarkerTrial, marker: str, marker_map: MarkerMap) -> np.ndarray:
    values = static.markers.get(marker)
    if values is None or np.isnan(values).all():
        raise InputDataError(f"the static trial has no marker '{marker}' (marker map {marker_map.name}, key "
                             f"{marker_map.key_of(marker)})", file=static.path, column=marker,
                             hint="the static trial must show every cluster marker and every joint marker")
    return np.nanmean(values, axis=0)


def _check_spread(path: Path, reference: np.ndarray, cluster: tuple[str, ...]) -> None:
    spread = np.linalg.svd(reference - reference.mean(axis=0), compute_uv=False)
    if spread[1] < MIN_SPREAD_M:
        raise InputDataError(f"the cluster {', '.join(cluster)} is nearly on one line ({1e3 * spread[1]:.1f} mm "
                             "across): its rotation cannot be fitted", file=path,
                             hint="a cluster needs three markers spread out on the segment")
