"""atomic_path: the file appears complete when the writer finished, and nothing is left when it did not."""

from __future__ import annotations

import pytest

from hzd_cli.io.atomic_file import atomic_path


def test_the_file_appears_when_the_writer_finished(tmp_path):
    target = tmp_path / "sub" / "fig.png"
    with atomic_path(target) as tmp:
        assert tmp.parent == target.parent and tmp.suffix == ".png" and tmp != target
        tmp.write_bytes(b"png")
    assert target.read_bytes() == b"png"
    assert [p.name for p in target.parent.iterdir()] == ["fig.png"]


@pytest.mark.parametrize("error", [ValueError, KeyboardInterrupt])
def test_nothing_is_left_when_the_writer_failed(tmp_path, error):
    target = tmp_path / "fig.png"
    target.write_bytes(b"old")
    with pytest.raises(error), atomic_path(target) as tmp:
        tmp.write_bytes(b"half")
        raise error
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]
