"""The plot stage: the PNG files of every artifact kind and the GIF of a simulated walk."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from PIL import Image

from tests.support.figures import ARTIFACTS_GROUP, EXPECTED, plot, png_size

pytestmark = pytest.mark.xdist_group(ARTIFACTS_GROUP)


@pytest.mark.parametrize("kind", sorted(EXPECTED))
def test_each_kind_writes_its_png_files(artifacts, tmp_path, kind):
    out = tmp_path / kind
    result = plot(artifacts[kind], "-o", out)
    assert result.exit_code == 0, result.output
    assert {p.name for p in out.iterdir()} == EXPECTED[kind]
    for name in EXPECTED[kind]:
        path = out / name
        width, height = png_size(path)
        assert 600 <= width <= 4000 and 300 <= height <= 3000, (name, width, height)
        assert path.stat().st_size > 20_000, name  # a blank figure compresses to a few KiB
        assert str(path) in result.output
    assert len(result.output.strip().splitlines()) == len(EXPECTED[kind])


@pytest.mark.slow
def test_gif_animates_all_simulated_steps(artifacts, tmp_path):
    result = plot(artifacts["simulate"], "-o", tmp_path, "--gif", "--json", "--dpi", "60")
    assert result.exit_code == 0, result.output
    files = [Path(f) for f in json.loads(result.stdout)["files"]]
    gif = tmp_path / "simulate_walk.gif"
    assert gif in files and gif.read_bytes()[:6] == b"GIF89a"
    with Image.open(gif) as im:
        assert 20 <= im.n_frames <= 100
        assert im.size[0] >= 300


def test_gif_of_another_kind_is_a_note_not_a_file(artifacts, tmp_path):
    result = plot(artifacts["fit"], "-o", tmp_path, "--gif")
    assert result.exit_code == 0, result.output
    assert "note: --gif" in result.output
    assert not list(tmp_path.glob("*.gif"))
