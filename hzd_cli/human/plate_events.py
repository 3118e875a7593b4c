"""Heel strikes from force plates, and their agreement with the marker-based ones.

A plate contact is a run of samples whose vertical force exceeds a threshold (20 N by
default), with dips shorter than :data:`MERGE_GAP_S` bridged and runs shorter than
:data:`MIN_CONTACT_S` dropped. The contact belongs to the leg whose heel marker is lower
(above its own ground level) at the onset: at a heel strike the other foot is in
push-off with its heel raised. A contact is a heel strike unless it starts with the
file (the foot was already down) or the same foot is already on another plate (it
steps across a plate border).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.human.trials import ForceTrial

#: Dips of the force below the threshold shorter than this are bridged, in [s].
MERGE_GAP_S = 0.03
#: Contacts shorter than this are ignored, in [s].
MIN_CONTACT_S = 0.05


@dataclass
class PlateContact:
    """One foot's contact with one plate.

    Attributes:
        plate: Plate label.
        leg: "R" or "L".
        start: Onset time in [s] (force rises through the threshold).
        end: Time the force falls through the threshold in [s].
        from_start: True if the plate was loaded in the first sample of the file.
    """

    plate: str
    leg: str
    start: float
    end: float
    from_start: bool


def plate_contacts(forces: ForceTrial, threshold: float, time: np.ndarray,
                   heel_heights: dict[str, np.ndarray]) -> list[PlateContact]:
    """All contacts of all plates, in order of onset.

    Args:
        forces: The force trial.
        threshold: Vertical force that marks contact in [N].
        time: Marker frame times, shape (N,), [s].
        heel_heights: Leg -> heel marker height, shape (N,), [m], filtered.
    """
    ground = {leg: np.percentile(z, 2.0) for leg, z in heel_heights.items()}
    contacts = []
    for k, plate in enumerate(forces.plates):
        for i, j in _runs(forces.vertical[:, k] > threshold, forces.rate):
            start = float(forces.time[i])
            lift = {leg: np.interp(start, time, z) - ground[leg] for leg, z in heel_heights.items()}
            contacts.append(PlateContact(plate, min(lift, key=lift.get), start, float(forces.time[j]), i == 0))
    return sorted(contacts, key=lambda c: c.start)


def plate_heel_strikes(contacts: list[PlateContact]) -> list[tuple[float, str]]:
    """Heel strikes (time [s], leg) among plate contacts, in time order."""
    strikes = []
    for c in contacts:
        on_already = any(o.leg == c.leg and o.start < c.start <= o.end for o in contacts if o is not c)
        if not c.from_start and not on_already:
            strikes.append((c.start, c.leg))
    return strikes


def match_strikes(reference: list[tuple[float, str]], other: list[tuple[float, str]],
                  max_gap: float) -> list[tuple[str, float, float]]:
    """Pair each reference strike with the nearest strike of the same leg in ``other``.

    Returns:
        (leg, reference time, other time) for every pair closer than ``max_gap`` [s].
    """
    pairs = []
    for t_ref, leg in reference:
        candidates = [t for t, l in other if l == leg and abs(t - t_ref) < max_gap]
        if candidates:
            pairs.append((leg, t_ref, min(candidates, key=lambda t: abs(t - t_ref))))
    return pairs


def _runs(loaded: np.ndarray, rate: float) -> list[tuple[int, int]]:
    """(first, last) sample index of each loaded run after bridging and dropping."""
    edges = np.diff(np.concatenate([[False], loaded, [False]]).astype(int))
    runs = list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))
    merged: list[list[int]] = []
    for i, j in runs:
        if merged and (i - merged[-1][1]) / rate < MERGE_GAP_S:
            merged[-1][1] = j
        else:
            merged.append([i, j])
    return [(int(i), int(j)) for i, j in merged if (j - i) / rate >= MIN_CONTACT_S]
