"""A simulated walk read for figures: multi-domain steps joined, with gaps for what a domain lacks."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from hzd_cli.stages.figures.simulation import plot_torques_forces
from hzd_cli.stages.figures.walk import read_walk
from tests.support.figures import ARTIFACTS_GROUP, png_size

pytestmark = pytest.mark.xdist_group(ARTIFACTS_GROUP)


def test_multi_domain_steps_are_joined_with_gaps_for_what_a_domain_lacks(artifacts, tmp_path):
    """Each simulated step cut into two 'domains' with different actuators and contacts."""
    walk = read_walk(artifacts["simulate"])
    split = []
    for seg in walk.segments:
        h = seg.t.size // 2
        for part, name, extra in ((slice(0, h), "first", "toe"), (slice(h, None), "second", "heel")):
            split.append(replace(seg, domain=name, t=seg.t[part], actual=seg.actual[part], desired=seg.desired[part],
                                 velocity=seg.velocity[part], angle=seg.angle[part], rate=seg.rate[part],
                                 torque={"hip": seg.torque["hip"][part], extra: seg.torque["hip"][part]},
                                 normal={extra: seg.normal["stance_foot"][part]},
                                 points={r: p[part] for r, p in seg.points.items()}))
    walk.segments = split
    t, actual, desired = walk.run(1)
    assert t[0] == 0.0 and actual.shape == desired.shape == (t.size, len(walk.names))
    assert actual[0, 0] == 0.0  # the velocity-modulating output relative to the step's start
    torques = walk.channels(1, "torque")
    assert set(torques) == {"hip", "toe", "heel"}
    h = split[2].t.size
    assert np.isnan(torques["heel"][:h]).all() and np.isfinite(torques["toe"][:h]).all()
    assert [name for _, name in walk.domain_starts(1)] == ["first", "second"]
    times, frames, steps = walk.frames(10)
    assert times.size == 10 and set(steps) == {0, 1} and frames["hip"].shape == (10, 2)
    path = plot_torques_forces(tmp_path / "torques.png", t, torques, walk.channels(1, "normal"),
                               limits=walk.limits(), domains=walk.domain_starts(1), title="two domains")
    assert png_size(path)[0] > 600
