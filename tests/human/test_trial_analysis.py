"""One trial from markers to its steps, on a synthetic walker with known segment pitches, landings
and walking direction."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.human.filtering import lowpass
from hzd_cli.human.sagittal import to_sagittal, walking_direction
from hzd_cli.human.segment_angles import segment_pitches, stance_angles
from hzd_cli.human.steps import normalised_grid
from hzd_cli.human.trial_analysis import analyse_trial
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.marker_set import body_points
from tests.support.raw_data import OPTIONS, write_fukuchi


def _synthetic_pitches(t: np.ndarray) -> dict[str, np.ndarray]:
    """Known segment pitches [rad] of a walker with a 1.1 s gait cycle (2 harmonics)."""
    out = {"pelvis": -0.2 + 0.03 * np.sin(4 * np.pi * t / 1.1)}
    for side, lag in (("R", 0.0), ("L", 0.5)):
        w = 2 * np.pi * (t / 1.1 + lag)
        thigh = 0.05 + 0.40 * np.sin(w)
        knee = 0.40 - 0.30 * np.cos(w + 1.0) + 0.08 * np.sin(2 * w)
        out.update({f"{side}.thigh": thigh, f"{side}.shank": thigh - knee,
                    f"{side}.foot": 0.30 * np.sin(w - 0.3) - 0.05})
    return out


def _landings(t: np.ndarray) -> np.ndarray:
    """Landing times [s] of both heels: 0.05 s after each heel's largest lead over the hip."""
    phase = np.linspace(0, 1.1, 1101, endpoint=False)
    p = _synthetic_pitches(phase)
    lead = 0.42 * np.sin(p["R.thigh"]) + 0.43 * np.sin(p["R.shank"]) - 0.06 * np.cos(p["R.foot"])
    first = phase[np.argmax(lead)] + 0.05
    return np.concatenate([np.arange(first + lag, t[-1] + 1.1, 1.1) for lag in (0.0, 0.55, -0.55)])


def _synthetic_markers(t: np.ndarray, angle: float) -> dict[str, np.ndarray]:
    """Marker positions [m] of the walker, walking along a direction rotated by ``angle``
    about the vertical from lab X, Y up, lateral offsets along the lab's horizontal normal.

    The whole body dips by 1 cm (a Gaussian of 35 ms) at each landing: that moves every
    marker by the same amount, so no pitch changes, and gives the heel its upward
    acceleration peak at the landing.
    """
    p = _synthetic_pitches(t)
    forward, lateral = np.array([np.cos(angle), 0, -np.sin(angle)]), np.array([np.sin(angle), 0, np.cos(angle)])
    up = np.array([0.0, 1.0, 0.0])
    dip = -0.01 * np.exp(-0.5 * ((t[:, None] - _landings(t)[None, :]) / 0.035) ** 2).sum(axis=1)

    def place(x: np.ndarray, z: np.ndarray, side_offset: float) -> np.ndarray:
        return np.outer(x, forward) + np.outer(z + dip, up) + side_offset * lateral + np.array([0.3, 0.0, -1.2])

    hip_x, hip_z = 1.25 * t, 0.92 + 0.02 * np.cos(4 * np.pi * t / 1.1)
    pp = p["pelvis"]
    m = {}
    for name, dx, side in (("ASIS", 0.12, 0.12), ("PSIS", -0.05, 0.05)):
        x, z = hip_x + dx * np.cos(pp), hip_z + 0.06 + dx * np.sin(pp)
        m[f"R.{name}"], m[f"L.{name}"] = place(x, z, side), place(x, z, -side)
    for side, s in (("R", 1.0), ("L", -1.0)):
        knee_x, knee_z = hip_x + 0.42 * np.sin(p[f"{side}.thigh"]), hip_z - 0.42 * np.cos(p[f"{side}.thigh"])
        ank_x, ank_z = knee_x + 0.43 * np.sin(p[f"{side}.shank"]), knee_z - 0.43 * np.cos(p[f"{side}.shank"])
        f = p[f"{side}.foot"]
        heel = (ank_x - 0.06 * np.cos(f), ank_z - 0.06 * np.sin(f) - 0.02)
        toe = (heel[0] + 0.20 * np.cos(f), heel[1] + 0.20 * np.sin(f))
        m.update({f"{side}.GTR": place(hip_x, hip_z, 0.15 * s), f"{side}.Knee": place(knee_x, knee_z, 0.08 * s),
                  f"{side}.Ankle": place(ank_x, ank_z, 0.07 * s), f"{side}.Heel": place(*heel, 0.05 * s),
                  f"{side}.MT1": place(*toe, 0.02 * s), f"{side}.MT5": place(*toe, 0.08 * s)})
    return m


def test_synthetic_walker_angles_and_direction(tmp_path: Path) -> None:
    t = np.arange(450) / 150.0
    angle = np.radians(-127.0)
    trial = read_marker_trial(write_fukuchi(tmp_path / "synthmkr.txt", t, _synthetic_markers(t, angle)))
    points = {k: lowpass(v, trial.rate, 6.0) for k, v in body_points(trial).items()}
    direction = walking_direction(points["pelvis"])
    np.testing.assert_allclose(direction, [np.cos(angle), 0, -np.sin(angle)], atol=1e-6)
    pitches = segment_pitches({k: to_sagittal(v, direction) for k, v in points.items()})
    truth = _synthetic_pitches(t)
    inner = slice(45, -45)  # the filter's edge transients
    for stance in ("R", "L"):
        got, want = stance_angles(pitches, stance), stance_angles(truth, stance)
        for name in want:
            np.testing.assert_allclose(got[name][inner], want[name][inner], atol=3e-3, err_msg=name)
    analysis = analyse_trial(0, trial, None, OPTIONS, body_points(trial))
    assert len(analysis.steps) >= 3
    landings = _landings(t)
    for strike, _ in analysis.marker_strikes:
        assert np.abs(landings - strike).min() * 150 < 1.0
    for step in analysis.steps:
        at = step.start + normalised_grid(101) * step.duration
        want = stance_angles(_synthetic_pitches(at), step.stance)
        for name, values in want.items():
            np.testing.assert_allclose(step.angles[name], values, atol=3e-3, err_msg=name)
