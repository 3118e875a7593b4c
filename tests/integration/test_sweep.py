"""hzd sweep on Dask distributed and hzd library: the library file, resume, failures, a real cluster."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import cloudpickle
import h5py
import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.gait_file import load_gait
from hzd_cli.pipelines.library.command import LibraryConfig, run_library
from hzd_cli.pipelines.library.library_file import Library
from hzd_cli.pipelines.sweep.command import run_sweep
from hzd_cli.pipelines.sweep.plan import SweepConfig
from hzd_cli.pipelines.sweep.worker import run_item
from tests.support.paths import REPO
from tests.support.sweep import subject, sweep_yaml

#: Every test here takes more than 10 s (docs/testing.md).
pytestmark = pytest.mark.slow

# The wrapped item functions below run on the workers: ship them by value (workers cannot import tests).
cloudpickle.register_pickle_by_value(sys.modules[__name__])

FAST = REPO / "configs" / "sweep_fast.yaml"
BIN = Path(sys.executable).parent


def index_rows(library: Path) -> int:
    with h5py.File(library, "r") as h5:
        return h5["index/key"].shape[0]


@pytest.fixture
def at_repo(monkeypatch):
    monkeypatch.chdir(REPO)


def test_fast_sweep_writes_every_item_and_the_library_picks_and_interpolates(tmp_path: Path, at_repo) -> None:
    library = tmp_path / "fast.h5"
    lines: list[str] = []
    result = run_sweep(SweepConfig(config=FAST, workers=2, output=library), progress=lines.append)
    assert result.ran == 4 and result.skipped == 0
    assert [e.status for e in result.entries] == ["ok"] * 4
    assert len([line for line in lines if "remaining" in line and "left" in line]) == 4
    read = Library.read(library)
    assert len(read.entries) == 4 and read.counts()["ok"] == 4
    report = read.report()
    assert "4 stable (100.0 %)" in report and "subject1" in report and "subject3" in report
    record = read.gait(read.entries[0])
    assert record.fixed_point.shape == (12,) and max(abs(record.eigenvalues)) < 1
    assert load_gait_yaml_ok(record.gait_yaml)

    between = run_library(LibraryConfig(library=library, speed=1.05, subject="subject1", verify=False,
                                        output=tmp_path / "q"))
    s = between.selection
    assert s.kind == "interpolated" and s.stable and s.weight == pytest.approx(0.5)
    # its map contracts ~1e-4-fold per step: plain iterations reach the fixed point, Newton starts there
    assert s.check.result.map_iterations >= 1 and s.check.result.newton_iterations == 0
    assert [e.v_hip for e in s.entries] == pytest.approx([1.0, 1.1])
    spec = load_gait(s.gait_file)
    assert spec.gait.v_hip == pytest.approx(1.05)
    assert s.check.artifact.is_file() and between.figure.is_file()

    nearest = run_library(LibraryConfig(library=library, speed=1.3, verify=False, output=tmp_path / "q")).selection
    assert nearest.kind == "nearest" and nearest.entries[0].v_hip == pytest.approx(1.1)
    assert load_gait(nearest.gait_file).initial_state is not None

    cli = CliRunner().invoke(hzd, ["library", str(library), "--speed", "1.0", "--outputs", "Y1", "--json",
                                   "-o", str(tmp_path / "cli")])
    assert cli.exit_code == 0, cli.output
    summary = json.loads(cli.stdout)
    assert summary["items"] == 4 and summary["selection"]["kind"] == "exact"


def load_gait_yaml_ok(text: str) -> bool:
    data = yaml.safe_load(text)
    return {"robot_choice", "outputs", "v_hip", "initial_state"} <= set(data)


def test_resume_after_a_kill_recomputes_nothing_finished(tmp_path: Path) -> None:
    """Three items on two workers, killed once the first is written: the third, started after it,
    cannot have finished."""
    config = sweep_yaml(tmp_path / "s.yaml", items=[{"subject": subject(1), "speed": 1.0},
                                                    {"subject": subject(1), "speed": 1.1},
                                                    {"subject": subject(3), "speed": 1.0}])
    library = tmp_path / "lib.h5"
    proc = subprocess.Popen([str(BIN / "hzd"), "sweep", str(config), "--workers", "2", "-o", str(library)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 90
    while not (library.is_file() and index_rows(library) >= 1):
        assert proc.poll() is None and time.time() < deadline, proc.communicate()
        time.sleep(0.1)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "run the same command again" in err
    before = {e.key: e for e in Library.read(library).entries}
    assert 1 <= len(before) < 3

    result = run_sweep(SweepConfig(config=config, workers=2, output=library), progress=lambda line: None)
    assert result.skipped == len(before) and result.ran == 3 - len(before)
    after = {e.key: e for e in Library.read(library).entries}
    assert len(after) == 3
    for key, entry in before.items():
        assert after[key] == entry            # same row: same finish time, worker, seconds
    again = run_sweep(SweepConfig(config=config, output=library), progress=lambda line: None)
    assert again.ran == 0 and again.skipped == 3 and again.where == "nothing to run"


def raising_at_speed_1_1(task: dict) -> dict:
    """An item function whose item at 1.1 m/s raises an exception that is not an hzd error."""
    if task["options"]["speed"] == 1.1:
        raise RuntimeError("a bug in the item")
    return run_item(task)


def test_failing_items_are_recorded_with_their_reason_and_the_others_complete(tmp_path: Path) -> None:
    config = sweep_yaml(tmp_path / "s.yaml", items=[
        {"subject": subject(1), "speed": 1.0},
        {"subject": subject(1), "speed": 1.0, "step_length": 2.0},         # a 2 m step: infeasible
        {"subject": subject(1), "speed": 1.0, "outputs": "p_hip,theta_sk"},  # two outputs: an hzd error
        {"subject": subject(1), "speed": 1.1}])                             # raises (see above)
    library = tmp_path / "lib.h5"
    result = run_sweep(SweepConfig(config=config, workers=2, output=library), progress=lambda line: None,
                       item=raising_at_speed_1_1)
    def entry(speed: float, step_length: float | None = None, outputs: str = "Y1"):
        return next(e for e in result.entries if (e.options["speed"], e.options["step_length"],
                                                  e.options["outputs"]) == (speed, step_length, outputs))

    ok, short, two, raising = entry(1.0), entry(1.0, 2.0), entry(1.0, outputs="p_hip,theta_sk"), entry(1.1)
    assert ok.status == "ok" and ok.cost > 0 and not ok.reason
    # infeasible; while the optimizer's trial points overflow math.exp, that surfaces as an error
    assert short.status in ("infeasible", "error") and short.reason
    assert two.status == "failed" and "four outputs" in two.reason
    assert raising.status == "error" and "RuntimeError: a bug in the item" in raising.reason
    with h5py.File(library, "r") as h5:
        assert set(h5["gaits"]) == {ok.key}
    # resume: the error items run again (the raising one now succeeds), the final ones do not
    resumed = run_sweep(SweepConfig(config=config, workers=1, output=library), progress=lambda line: None)
    assert resumed.ran == 1 + (short.status == "error") and resumed.skipped == 4 - resumed.ran
    assert {e.key: e.status for e in resumed.entries}[raising.key] == "ok"


def dying_once(task: dict) -> dict:
    """An item function whose first call kills its worker process."""
    marker = Path(task["run_options"]["subject"]).parent / "died"
    if not marker.exists():
        marker.touch()
        os._exit(1)
    return run_item(task)


def test_an_item_on_a_dead_worker_is_run_again(tmp_path: Path) -> None:
    data = tmp_path / "data"
    data.mkdir()
    (data / "subject1.csv").write_bytes(Path(subject(1)).read_bytes())
    config = sweep_yaml(tmp_path / "s.yaml", axes={"subject": [str(data / "subject1.csv")], "speed": [1.0]})
    result = run_sweep(SweepConfig(config=config, workers=1, output=tmp_path / "lib.h5"), progress=lambda line: None,
                       item=dying_once)      # the nanny restarts the worker, the scheduler runs the item again
    assert (data / "died").exists()
    assert [e.status for e in result.entries] == ["ok"]


def test_sweep_on_a_separate_scheduler_and_worker(tmp_path: Path) -> None:
    scheduler_file = tmp_path / "scheduler.json"
    started = []
    try:
        started.append(subprocess.Popen([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                                         "--no-dashboard", "--scheduler-file", str(scheduler_file)],
                                        cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        deadline = time.time() + 60
        while not scheduler_file.is_file():
            assert time.time() < deadline and started[0].poll() is None, "the scheduler did not start"
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        started.append(subprocess.Popen([str(BIN / "dask"), "worker", "--scheduler-file", str(scheduler_file),
                                         "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                                         "--local-directory", str(tmp_path / "worker")],
                                        cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        config = sweep_yaml(tmp_path / "s.yaml", axes={"subject": [subject(1)], "speed": [1.0]})
        library = tmp_path / "lib.h5"
        cli = CliRunner().invoke(hzd, ["sweep", str(config), "--scheduler", address, "-o", str(library), "--json"])
        assert cli.exit_code == 0, cli.output
        summary = json.loads(cli.stdout)
        assert summary["ran"] == 1 and summary["counts"]["ok"] == 1
        assert address in summary["cluster"]
        workers = {e.worker for e in Library.read(library).entries}
        assert len(workers) == 1 and str(os.getpid()) not in next(iter(workers))
    finally:
        for proc in reversed(started):
            proc.terminate()
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
