"""The shared check of a stage's paths: outputs never replace inputs, inputs are what they claim."""

from __future__ import annotations

from pathlib import Path

import pytest

from hzd_cli.errors import ArtifactError, ConfigError
from hzd_cli.io.path_checks import check_paths, inputs_of, outputs_of
from hzd_cli.stages.export import ExportConfig
from hzd_cli.stages.figures.plot import FiguresConfig
from hzd_cli.stages.prepare_data import PrepareDataConfig
from hzd_cli.stages.simulate import SimulateConfig


def test_options_are_told_apart_by_name_and_section():
    config = PrepareDataConfig(raw=[Path("a.txt"), Path("b.txt")], output=Path("s.csv"), static=Path("st.trc"))
    assert [p for _, p in inputs_of(config, "prepare-data")] == [Path("a.txt"), Path("b.txt"), Path("st.trc")]
    assert [p for _, p in outputs_of(config, "prepare-data")] == [Path("s.csv"), Path("s.prepare-data.h5")]
    plot = FiguresConfig(artifact=Path("x.h5"), output=Path("figs"))
    assert inputs_of(plot, "figures") == [("--artifact", Path("x.h5"))]
    export = ExportConfig(gait=Path("g.yaml"), format="csv", output=Path("t.csv"))
    assert [p for _, p in outputs_of(export, "export-trajectory")] == [Path("t.csv"), Path("t.h5")]


def test_an_output_through_a_symlink_to_an_input_is_refused(tmp_path):
    (tmp_path / "g.yaml").write_text("a: 1\n")
    (tmp_path / "link.yaml").symlink_to(tmp_path / "g.yaml")
    with pytest.raises(ConfigError, match="never writes over its input"):
        check_paths(SimulateConfig(gait=tmp_path / "g.yaml", output=tmp_path / "link.yaml"), "simulate")


def test_inputs_an_earlier_stage_writes_are_not_checked_yet(tmp_path):
    old = tmp_path / "optimize-phzd.h5"
    old.write_bytes(b"an artifact of an older hzd")
    config = SimulateConfig(gait=old, output=tmp_path / "simulate.h5")
    with pytest.raises(ArtifactError, match="not an HDF5 file"):
        check_paths(config, "simulate")
    check_paths(config, "simulate", not_yet_written=["gait"])
