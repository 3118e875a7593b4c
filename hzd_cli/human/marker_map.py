"""Marker maps: which markers of a lab's marker set give which body point.

A map is data, never code: the mapping of a YAML file (``--markers FILE.yaml``) or of one
of the presets shipped in ``hzd_cli/io/lab/marker_maps/`` (``--markers plug-in-gait``),
both read by :mod:`hzd_cli.io.lab.marker_map_file`. Keys (docs/formats.md has an example):

* ``pelvis``: ``right_asis``, ``left_asis`` and either ``right_psis`` + ``left_psis`` or
  ``sacrum`` (one marker each);
* ``hip_centre``: ``harrington`` or ``bell`` (regressions from the pelvis markers,
  :mod:`hzd_cli.human.hip_joint_centre`), or ``{right: MARKERS, left: MARKERS}``
  (e.g. the greater-trochanter markers);
* ``right`` and ``left``: ``knee``, ``ankle``, ``heel``, ``toe`` (one marker, or a list
  whose midpoint is the point: lateral and medial epicondyles give the knee centre),
  optionally ``thigh_cluster`` and ``shank_cluster`` (three or more markers each, for
  ``--static``);
* optionally ``description`` (written to the subject file).

Every problem is a :class:`~hzd_cli.errors.ConfigError` naming the file and the key.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError

#: Hip-centre rules that are regressions from the pelvis markers.
HIP_REGRESSIONS = ("harrington", "bell")
SIDE_KEYS = {"R": "right", "L": "left"}
#: The legs, right first, as body points name them (``R.knee``, ``L.heel``).
SIDES = tuple(SIDE_KEYS)
LEG_POINTS = ("knee", "ankle", "heel", "toe")
CLUSTERS = ("thigh_cluster", "shank_cluster")
#: Smallest number of markers of a cluster (a rigid frame needs three not on one line).
MIN_CLUSTER_MARKERS = 3
_TOP_KEYS = ("description", "pelvis", "hip_centre", "right", "left")
_PELVIS_KEYS = ("right_asis", "left_asis", "right_psis", "left_psis", "sacrum")


@dataclass(frozen=True)
class LegMap:
    """The markers of one leg; each point is the mean of its markers.

    Attributes:
        hip: Markers of the hip centre (empty when it comes from a regression).
        knee, ankle, heel, toe: Markers averaged for each point.
        thigh_cluster, shank_cluster: Cluster markers (empty if none).
    """

    hip: tuple[str, ...]
    knee: tuple[str, ...]
    ankle: tuple[str, ...]
    heel: tuple[str, ...]
    toe: tuple[str, ...]
    thigh_cluster: tuple[str, ...] = ()
    shank_cluster: tuple[str, ...] = ()

    def points(self) -> dict[str, tuple[str, ...]]:
        """Point name (``hip`` only if given by markers) -> its markers."""
        named = {"hip": self.hip, "knee": self.knee, "ankle": self.ankle, "heel": self.heel, "toe": self.toe}
        return {k: v for k, v in named.items() if v}


@dataclass(frozen=True)
class MarkerMap:
    """A whole marker map.

    Attributes:
        name: Preset name or file name.
        source: Where it was read from (file path, or ``preset NAME``).
        pelvis: Pelvis key (``right_asis`` ...) -> marker name.
        hip_centre: ``"markers"``, ``"harrington"`` or ``"bell"``.
        legs: ``"R"``/``"L"`` -> :class:`LegMap`.
        description: One line for the subject file's ``marker_set``.
    """

    name: str
    source: str
    pelvis: dict[str, str]
    hip_centre: str
    legs: dict[str, LegMap]
    description: str

    def key_of(self, marker: str) -> str:
        """The map key that names ``marker`` (for messages), e.g. ``right.knee``."""
        for key, name in self.pelvis.items():
            if name == marker:
                return f"pelvis.{key}"
        for side, leg in self.legs.items():
            for point in ("hip",) + LEG_POINTS + CLUSTERS:
                if marker in getattr(leg, point):
                    return "hip_centre." + SIDE_KEYS[side] if point == "hip" else f"{SIDE_KEYS[side]}.{point}"
        return "?"

    def pelvis_markers(self) -> list[str]:
        """The pelvis markers, ASIS first."""
        return list(self.pelvis.values())


def parse_marker_map(data: Any, name: str, source: str, file: Path | None = None) -> MarkerMap:
    """Check a map's mapping (see module docstring) and build the :class:`MarkerMap`."""
    if not isinstance(data, dict):
        raise ConfigError("a marker map must be a mapping with keys pelvis, hip_centre, right, left", file=file)
    _check_keys(data, _TOP_KEYS, "", file)
    for key in ("pelvis", "hip_centre", "right", "left"):
        if key not in data:
            raise ConfigError("required key is missing", file=file, key=key,
                              hint="a map needs pelvis, hip_centre, right and left (docs/formats.md)")
    pelvis = _pelvis(data["pelvis"], file)
    hip_rule, hips = _hip_centre(data["hip_centre"], file)
    legs = {side: _leg(data[key], key, hips.get(key, ()), file) for side, key in SIDE_KEYS.items()}
    description = data.get("description") or f"marker map {name}"
    if not isinstance(description, str):
        raise ConfigError("must be one line of text", file=file, key="description")
    return MarkerMap(name, source, pelvis, hip_rule, legs, description)


def _pelvis(value: Any, file: Path | None) -> dict[str, str]:
    if not isinstance(value, dict):
        raise ConfigError("must be a mapping such as {right_asis: RASI, left_asis: LASI, sacrum: SACR}",
                          file=file, key="pelvis")
    _check_keys(value, _PELVIS_KEYS, "pelvis.", file)
    pelvis = {k: _one_marker(v, file, f"pelvis.{k}") for k, v in value.items()}
    for key in ("right_asis", "left_asis"):
        if key not in pelvis:
            raise ConfigError("required key is missing", file=file, key=f"pelvis.{key}")
    has_psis = "right_psis" in pelvis and "left_psis" in pelvis
    if ("right_psis" in pelvis) != ("left_psis" in pelvis) or not (has_psis or "sacrum" in pelvis):
        raise ConfigError("give both right_psis and left_psis, or sacrum", file=file, key="pelvis",
                          hint="the posterior pelvis point is the PSIS midpoint or the sacral marker")
    return pelvis


def _hip_centre(value: Any, file: Path | None) -> tuple[str, dict[str, tuple[str, ...]]]:
    if isinstance(value, str):
        if value not in HIP_REGRESSIONS:
            raise ConfigError(f"{value!r} is not a hip-centre rule", file=file, key="hip_centre",
                              hint=f"use {' or '.join(HIP_REGRESSIONS)}, or {{right: MARKER, left: MARKER}}")
        return value, {}
    if not isinstance(value, dict):
        raise ConfigError("must be harrington, bell or {right: MARKER, left: MARKER}", file=file, key="hip_centre")
    _check_keys(value, ("right", "left"), "hip_centre.", file)
    hips = {}
    for key in ("right", "left"):
        if key not in value:
            raise ConfigError("required key is missing", file=file, key=f"hip_centre.{key}")
        hips[key] = _markers(value[key], file, f"hip_centre.{key}")
    return "markers", hips


def _leg(value: Any, side: str, hip: tuple[str, ...], file: Path | None) -> LegMap:
    if not isinstance(value, dict):
        raise ConfigError("must be a mapping with keys knee, ankle, heel, toe", file=file, key=side)
    _check_keys(value, LEG_POINTS + CLUSTERS, f"{side}.", file)
    points = {}
    for key in LEG_POINTS:
        if key not in value:
            raise ConfigError("required key is missing", file=file, key=f"{side}.{key}")
        points[key] = _markers(value[key], file, f"{side}.{key}")
    clusters = {}
    for key in CLUSTERS:
        if key in value:
            clusters[key] = _markers(value[key], file, f"{side}.{key}")
            if len(set(clusters[key])) < MIN_CLUSTER_MARKERS:
                raise ConfigError(f"a cluster needs at least {MIN_CLUSTER_MARKERS} different markers",
                                  file=file, key=f"{side}.{key}")
    return LegMap(hip=hip, **points, **clusters)


def _markers(value: Any, file: Path | None, key: str) -> tuple[str, ...]:
    """One marker name or a non-empty list of them."""
    names = value if isinstance(value, list) else [value]
    if not names:
        raise ConfigError("names no marker (empty list)", file=file, key=key, hint="give one marker or a list")
    return tuple(_one_marker(v, file, key) for v in names)


def _one_marker(value: Any, file: Path | None, key: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ConfigError(f"{value!r} is not a marker name", file=file, key=key,
                          hint="marker names are text, as in the trial's header")
    return value.strip()


def _check_keys(mapping: dict[Any, Any], known: tuple[str, ...], prefix: str, file: Path | None) -> None:
    for key in mapping:
        if key not in known:
            raise ConfigError(f"unknown key; known keys: {', '.join(known)}", file=file, key=f"{prefix}{key}")
