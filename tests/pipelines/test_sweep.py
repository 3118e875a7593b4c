"""hzd sweep's plan (no cluster): the product of the axes and the explicit items, a run
configuration as the base, config errors naming the key, an infeasible item as an outcome."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest
import yaml

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.pipelines.sweep import worker
from hzd_cli.pipelines.sweep.driver import terminate_as_interrupt
from hzd_cli.pipelines.sweep.plan import SweepConfig, plan_sweep
from hzd_cli.pipelines.sweep.worker import run_item
from tests.support.paths import REPO
from tests.support.sweep import subject, sweep_yaml


def test_plan_expands_the_product_and_the_explicit_items(tmp_path: Path) -> None:
    config = sweep_yaml(tmp_path / "s.yaml", axes={"subject": [subject(1), subject(2)], "outputs": ["Y1", "Y6"],
                                                     "speed": [1.0, 1.1, 1.2]},
                        items=[{"subject": subject(3), "outputs": "Y3", "step_length": 0.55},
                               {"subject": subject(1), "outputs": "Y1", "speed": 1.0}])   # a duplicate
    _, plan = plan_sweep(SweepConfig(config=config))
    assert len(plan.items) == 2 * 2 * 3 + 1
    assert len({i.key for i in plan.items}) == len(plan.items)
    assert all(i.options["starts"] == 1 and i.stability["verify"] is False for i in plan.items)
    assert plan.items[-1].options["step_length"] == 0.55 and plan.items[-1].options["speed"] is None
    assert plan.output == Path("out/sweep/s.h5")
    again = plan_sweep(SweepConfig(config=config, output=tmp_path / "lib.h5"))[1]
    assert [i.key for i in again.items] == [i.key for i in plan.items]      # keys do not depend on the output


def test_the_base_experiment_may_be_a_run_configuration(tmp_path: Path) -> None:
    config = tmp_path / "s.yaml"
    config.write_text(yaml.safe_dump({"base": str(REPO / "configs" / "fast.yaml"),
                                      "axes": {"subject": [subject(1)], "speed": [1.0, 1.2]}}))
    _, plan = plan_sweep(SweepConfig(config=config))
    assert [i.options["speed"] for i in plan.items] == [1.0, 1.2]
    assert all(i.options["starts"] == 1 and i.options["outputs"] == "Y1" for i in plan.items)   # its optimize-phzd
    assert plan.items[0].stability["verify"] is False and plan.items[0].label == "speed=1.0"


@pytest.mark.parametrize("section, key", [
    ({"axes": {"speed": ["fast"]}}, "sweep.axes.speed"),
    ({"axes": {"sped": [1.0]}}, "sweep.axes.sped"),
    ({"base": {"output": "x.h5"}, "axes": {"speed": [1.0]}}, "sweep.base.output"),
    ({"axes": {"speed": [1.0]}, "stability": {"gait": "g.h5"}}, "sweep.stability.gait"),
    ({"axes": {"speed": [1.0]}, "worker": 2}, "sweep.worker"),
    ({}, "sweep.axes"),
])
def test_config_errors_name_the_key(tmp_path: Path, section: dict, key: str) -> None:
    section.setdefault("base", {}).setdefault("subject", subject(1))
    with pytest.raises(ConfigError) as info:
        plan_sweep(SweepConfig(config=sweep_yaml(tmp_path / "s.yaml", **section)))
    assert info.value.key == key


def test_a_missing_subject_file_stops_the_sweep_before_it_runs(tmp_path: Path) -> None:
    config = sweep_yaml(tmp_path / "s.yaml", axes={"subject": [str(tmp_path / "nobody.csv")], "speed": [1.0]})
    with pytest.raises(ConfigError, match="nobody.csv"):
        plan_sweep(SweepConfig(config=config))


def test_an_infeasible_optimization_is_an_outcome_not_an_exception(monkeypatch, tmp_path: Path) -> None:
    def infeasible(config):
        raise InfeasibleError("no start satisfied the PHZD constraints", domain="single_support")

    monkeypatch.setattr(worker, "run_optimize", infeasible)
    _, plan = plan_sweep(SweepConfig(config=sweep_yaml(tmp_path / "s.yaml", axes={"subject": [subject(1)]})))
    result = run_item(plan.items[0].task())
    assert result["status"] == "infeasible" and "no start satisfied" in result["reason"]
    assert result["seconds"] >= 0 and result["key"] == plan.items[0].key


def test_sigterm_sets_the_stop_event_and_raises_nothing_where_it_lands() -> None:
    """An exception raised by the handler could land in a weakref callback, where Python drops it."""
    before = signal.getsignal(signal.SIGTERM)
    with terminate_as_interrupt() as stop:
        assert not stop.is_set()
        os.kill(os.getpid(), signal.SIGTERM)
        deadline = time.time() + 5
        while not stop.is_set() and time.time() < deadline:
            time.sleep(0.01)
        assert stop.is_set()
    assert signal.getsignal(signal.SIGTERM) is before
