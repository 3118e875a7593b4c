"""A gait for a requested speed, from a library: ``hzd library --speed V``.

The stable gait at that speed if the library has one; else the walking-function
parameters x interpolated linearly, x = (1 - w) x_lo + w x_hi, between the two stable
neighbours of one family that bracket it (best brackets first, at most
:data:`MAX_INTERPOLATIONS`), each checked by the stability stage, since an interpolated
gait satisfies the PHZD constraints (C1), (C2) (Ames Theorem 1) only approximately; else
the nearest stable gait. The gait is written as a gait YAML (:mod:`hzd_cli.io.gait_file`)
that ``hzd simulate``, ``hzd stability`` and ``hzd export-trajectory`` take.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.errors import HzdError
from hzd_cli.io.artifact import write_text_atomic
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.pipelines.library.entry import Entry
from hzd_cli.pipelines.library.families import (
    best_per_speed,
    families_of,
    options_label,
    rank,
)
from hzd_cli.pipelines.library.library_file import Library
from hzd_cli.stages.stability import (
    StabilityConfig,
    StabilityStageResult,
    run_stability,
)

#: Interpolations ``hzd library --speed`` checks (best brackets first) before it gives the nearest gait.
MAX_INTERPOLATIONS = 3


@dataclass
class Selection:
    """The gait chosen for a requested speed.

    Attributes:
        speed: Requested hip velocity [m/s].
        kind: ``exact`` (a library gait at that speed), ``interpolated`` or ``nearest``.
        entries: The library entries used (one, or the two neighbours).
        weight: Interpolation weight w of the upper neighbour (x = (1 - w) x_lo + w x_hi).
        gait_file: The gait YAML written.
        check: Stability of an interpolated gait (None otherwise).
        residuals: max |(C1)| and max |(C2)| of an interpolated gait (PHZD holds only approximately).
        note: Why an interpolation was not taken, when it was not.
    """

    speed: float
    kind: str
    entries: list[Entry]
    weight: float
    gait_file: Path
    check: StabilityStageResult | None = None
    residuals: dict[str, float] = field(default_factory=dict)
    note: str = ""

    @property
    def stable(self) -> bool:
        return self.check.result.stable if self.check else all(e.stable for e in self.entries)

    @property
    def max_magnitude(self) -> float:
        if self.check:
            return float(np.max(self.check.result.magnitudes))
        return self.entries[0].max_magnitude

    def summary(self) -> dict[str, Any]:
        return {"speed": self.speed, "kind": self.kind, "keys": [e.key for e in self.entries],
                "neighbour_speeds": [e.v_hip for e in self.entries], "weight": self.weight,
                "gait": str(self.gait_file), "stable": self.stable, "max_magnitude": self.max_magnitude,
                "residuals": self.residuals, "note": self.note,
                "stability_artifact": str(self.check.artifact) if self.check else None}

    def report(self, names: list[str]) -> str:
        first = self.entries[0]
        label = options_label(first.options, names)
        if self.kind == "interpolated":
            lo, hi = self.entries
            r = self.check.result
            lines = [f"v = {self.speed:g} m/s: interpolated between {label} at v = {lo.v_hip:g} (cost {lo.cost:.3f}) "
                     f"and v = {hi.v_hip:g} (cost {hi.cost:.3f}), w = {self.weight:.3f}",
                     f"  PHZD residuals of the interpolated gait: (C1) {self.residuals['C1']:.2e}, "
                     f"(C2) {self.residuals['C2']:.2e}",
                     f"  checked: {'STABLE' if r.stable else 'UNSTABLE'}, max |lambda| {np.max(r.magnitudes):.4f} "
                     f"({self.check.seconds:.1f} s); stability artifact {self.check.artifact}"]
            if self.check.contraction is not None:
                lines.append(f"  a simulation perturbed along the dominant eigenvector contracts by "
                             f"{self.check.contraction:.4f} per step")
        else:
            lines = [f"v = {self.speed:g} m/s: {'the' if self.kind == 'exact' else 'nearest'} stable gait {label} at "
                     f"v = {first.v_hip:g} m/s, cost {first.cost:.3f}, max |lambda| {first.max_magnitude:.4f}"]
        if self.note:
            lines.append(f"  {self.note}")
        return "\n".join(lines + [f"  gait: {self.gait_file}"])


def select(library: Library, entries: list[Entry], speed: float, out: Path, *, verify: bool) -> Selection:
    """The stable gait at ``speed``; else interpolated between stable neighbours and checked; else the nearest."""
    stable = [e for e in entries if e.stable and math.isfinite(e.v_hip)]
    if not stable:
        raise HzdError("the library holds no stable gait" + (" matching the filters" if len(entries) <
                                                                len(library.entries) else ""))
    exact = [e for e in stable if abs(e.v_hip - speed) <= 5e-4]
    if exact:
        best = min(exact, key=rank)
        return Selection(speed, "exact", [best], 0.0, write_gait_yaml(library, best, out))
    note = ""
    for lo, hi, w in brackets(stable, speed)[:MAX_INTERPOLATIONS]:
        selection = interpolate(library, lo, hi, w, speed, out, verify=verify)
        if selection.stable:
            return selection
        note = (f"the gait interpolated between v = {lo.v_hip:g} and {hi.v_hip:g} is not stable (max |lambda| "
                f"{selection.max_magnitude:.3f}); ")
    nearest = min(stable, key=lambda e: (abs(e.v_hip - speed), rank(e)))
    if not note:
        note = "no two stable gaits of one family bracket this speed; "
    return Selection(speed, "nearest", [nearest], 0.0, write_gait_yaml(library, nearest, out),
                     note=note + "the nearest stable gait is given instead")


def brackets(stable: list[Entry], speed: float) -> list[tuple[Entry, Entry, float]]:
    """Stable neighbours (lo, hi, w) of one family with v_lo < speed < v_hi, best first (lowest
    interpolated cost, then narrowest bracket)."""
    found = []
    for members in families_of(stable).values():
        best = sorted(best_per_speed(members).values(), key=lambda e: e.v_hip)
        for lo, hi in zip(best, best[1:]):
            if lo.v_hip < speed < hi.v_hip:
                w = (speed - lo.v_hip) / (hi.v_hip - lo.v_hip)
                found.append(((1 - w) * lo.cost + w * hi.cost, hi.v_hip - lo.v_hip, lo, hi, w))
    return [(lo, hi, w) for *_, lo, hi, w in sorted(found, key=lambda t: t[:2])]


def interpolate(library: Library, lo: Entry, hi: Entry, w: float, speed: float, out: Path, *,
                verify: bool) -> Selection:
    """Parameters (1 - w) x_lo + w x_hi written as a gait YAML and checked by the stability stage."""
    a, b = library.gait(lo).spec(), library.gait(hi).spec()
    if (a.gait.outputs, a.gait.functions, a.gait.velocity_output) != (b.gait.outputs, b.gait.functions,
                                                                      b.gait.velocity_output):
        raise HzdError(f"{library.path}: gaits {lo.key[:12]} and {hi.key[:12]} have different outputs; "
                       "they cannot be interpolated")
    x = (1.0 - w) * a.gait.vector() + w * b.gait.vector()
    gait = a.gait.with_vector(x).with_tau_offset(None)
    path = out / f"gait_v{speed:.3f}.yaml"
    _write_yaml(path, lo, gait.to_dict(), a.epsilon, a.y1_gain, None,
                f"interpolated (w = {w:.4f}) between library gaits {lo.key[:12]} (v = {lo.v_hip:g}) and "
                f"{hi.key[:12]} (v = {hi.v_hip:g}) of {library.path}")
    check = run_stability(StabilityConfig(gait=path, verify=verify, output=path.with_suffix(".stability.h5")))
    point = PHZDConstraints(check.loop.system).point(check.loop.gait)
    residuals = {"C1": float(np.max(np.abs(point.c1))), "C2": float(np.max(np.abs(point.c2)))}
    return Selection(speed, "interpolated", [lo, hi], w, path, check, residuals)


def write_gait_yaml(library: Library, entry: Entry, out: Path) -> Path:
    """A library gait as a gait YAML (its fixed point as the initial state)."""
    record = library.gait(entry)
    spec = record.spec()
    path = out / f"gait_v{entry.v_hip:.3f}.yaml"
    state = record.fixed_point if record.fixed_point is not None else spec.initial_state
    _write_yaml(path, entry, spec.gait.to_dict(), spec.epsilon, spec.y1_gain, state,
                f"library gait {entry.key[:12]} of {library.path}")
    return path


def _write_yaml(path: Path, entry: Entry, gait: dict[str, Any], epsilon: float, y1_gain: float | None,
                state: np.ndarray | None, origin: str) -> None:
    """A gait YAML (the format of :mod:`hzd_cli.io.gait_file`) for an entry's robot and subject."""
    o = entry.options
    data = {"robot": o["robot"], "subject": o["subject"], **({"params": o["params"]} if o.get("params") else {}),
            "placement": o["placement"], "actuation": o["actuation"], "epsilon": float(epsilon),
            **({"y1_gain": float(y1_gain)} if y1_gain is not None else {}), **gait}
    if state is not None:
        half = len(state) // 2
        data["initial_state"] = {"q": state[:half].tolist(), "v": state[half:].tolist()}
    write_text_atomic(path, f"# {origin}\n" + yaml.safe_dump(data, sort_keys=False))

