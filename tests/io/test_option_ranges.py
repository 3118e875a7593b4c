"""Every numeric option has one declared range, checked where the value enters (YAML or flag)."""

from __future__ import annotations

import dataclasses
import math
import typing

import pytest

from hzd_cli.errors import ConfigError
from hzd_cli.io.config import resolve
from hzd_cli.io.option_ranges import RANGES, Range, above, at_least
from hzd_cli.pipelines.library.command import LibraryConfig
from hzd_cli.pipelines.reproduce.papers import ReproduceConfig
from hzd_cli.pipelines.run.plan import RunConfig
from hzd_cli.pipelines.sweep.plan import SweepConfig
from hzd_cli.stages.export import ExportConfig
from hzd_cli.stages.figures.plot import FiguresConfig
from hzd_cli.stages.fit import FitConfig
from hzd_cli.stages.optimize import OptimizeConfig
from hzd_cli.stages.prepare_data import PrepareDataConfig
from hzd_cli.stages.robot_build import RobotBuildConfig, RobotShowConfig
from hzd_cli.stages.simulate import SimulateConfig
from hzd_cli.stages.slip_gait import SlipConfig
from hzd_cli.stages.stability import StabilityConfig
from hzd_cli.stages.validate import ValidateConfig

CONFIGS = (PrepareDataConfig, FitConfig, OptimizeConfig, SimulateConfig, StabilityConfig, ExportConfig,
           FiguresConfig, ValidateConfig, RobotBuildConfig, RobotShowConfig, SlipConfig, LibraryConfig,
           ReproduceConfig, SweepConfig, RunConfig)


def _numeric(cls: type) -> list[dataclasses.Field]:
    hints = typing.get_type_hints(cls)
    return [f for f in dataclasses.fields(cls)
            if {int, float} & ({hints[f.name]} | set(typing.get_args(hints[f.name])))]


@pytest.mark.parametrize("cls", CONFIGS, ids=lambda c: c.__name__)
def test_every_numeric_option_has_a_range_that_holds_its_default(cls):
    for fld in _numeric(cls):
        assert fld.name in RANGES, f"{cls.__name__}.{fld.name} has no declared range"
        if fld.default not in (None, dataclasses.MISSING):
            assert RANGES[fld.name].contains(fld.default), f"{cls.__name__}.{fld.name}"


def test_ranges_refuse_nan_infinity_and_their_ends():
    assert not above(0.0).contains(0.0) and above(0.0).contains(1e-12)
    assert at_least(1).contains(1) and not at_least(1).contains(0)
    for r in (Range(), above(0.0), at_least(1, 5)):
        assert not r.contains(math.nan) and not r.contains(math.inf) and not r.contains(-math.inf)
    assert str(above(0.0, 1.0)) == "> 0 and <= 1" and str(at_least(1)) == ">= 1" and str(Range()) == "finite"


@pytest.mark.parametrize("key,value", [("epsilon", 0.0), ("epsilon", math.nan), ("starts", 0), ("step", -1e-4),
                                       ("rtol", -1.0), ("atol", math.inf), ("steps", 0)])
def test_the_same_range_holds_for_flags_and_yaml(key, value, tmp_path):
    cls = StabilityConfig if key in ("step", "atol", "rtol", "epsilon") else FitConfig if key == "starts" \
        else SimulateConfig
    required = {f.name: tmp_path / "x" for f in dataclasses.fields(cls) if f.name in ("gait", "subject")}
    for source in ("flags", "file_values"):
        with pytest.raises(ConfigError) as caught:
            resolve(cls, file=tmp_path / "c.yaml", **{source: required | {key: value}})
        assert "out of range" in caught.value.message and str(RANGES[key]) in caught.value.message
        assert key.replace("_", "-") in caught.value.message


def _numbers(data, key=""):
    """(option, number) of every number in a configuration mapping, lists of an axis included."""
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _numbers(v, str(k).replace("-", "_"))
    elif isinstance(data, list):
        for v in data:
            yield from _numbers(v, key)
    elif isinstance(data, (int, float)) and not isinstance(data, bool):
        yield key, data


def test_the_shipped_configurations_are_in_range():
    from hzd_cli.io.config import load_yaml
    from tests.support.paths import REPO
    checked = 0
    for path in sorted((REPO / "configs").glob("*.yaml")):
        for option, value in _numbers(load_yaml(path)):
            if option in RANGES:
                assert RANGES[option].contains(value), f"{path.name}: {option} = {value}"
                checked += 1
    assert checked > 20
