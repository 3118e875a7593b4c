"""``hzd run``: the fast configuration end to end, the skip rule and --force, config errors, a failing
stage, every shipped configuration planned, and AMBER2's zhao2016 configuration run.

ATRIAS's zhao2016 configuration is planned here but not run: its run repeated what CI's `make
reproduce-fast` runs and checks (the zhao2016 reproduction's ATRIAS gait, from the same optimize to
the Poincare map and the figures; hzd_cli/pipelines/reproduce/zhao2016.py), see
:func:`test_every_shipped_run_config_plans_every_stage`."""

from __future__ import annotations

import json
from pathlib import Path

import h5py
import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.io.artifact import artifact_inputs
from hzd_cli.io.config import load_yaml
from hzd_cli.pipelines.run.config import RunConfig
from hzd_cli.pipelines.run.plan import plan
from hzd_cli.pipelines.run.stages_table import SECTIONS
from hzd_cli.pipelines.run.stages_table import STAGES as RUN_STAGES
from tests.support.amber2 import AMBER2_RUN
from tests.support.paths import REPO

FAST = REPO / "configs" / "fast.yaml"
STAGES = ["prepare-data", "fit-human", "optimize-phzd", "simulate", "stability", "export-trajectory"]
FIGURES = {"fit-human": ["fit_outputs.png"], "optimize-phzd": ["optimize_outputs.png"],
           "simulate": ["simulate_outputs.png", "simulate_phase.png", "simulate_tiles.png", "simulate_torques.png"],
           "stability": ["stability_eigenvalues.png"]}
ALL = STAGES + [f"figures/{s}" for s in FIGURES]


@pytest.fixture(autouse=True)
def in_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    """The configs name their data relative to the repository root, as `make demo` runs them."""
    monkeypatch.chdir(REPO)


def hzd_run(*args: str | Path) -> tuple[int, dict | None, str]:
    """Exit code, the --json summary (None on failure) and stderr of `hzd run ARGS --json`."""
    result = CliRunner().invoke(hzd, ["run", *map(str, args), "--json"])
    summary = json.loads(result.stdout) if result.exit_code == 0 else None
    return result.exit_code, summary, result.stderr


def edited(tmp_path: Path, name: str, section: str, key: str, value: object) -> Path:
    """A copy of the fast configuration with one option changed."""
    data = yaml.safe_load(FAST.read_text())
    data[section] = (data.get(section) or {}) | {key: value}
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.slow
def test_fast_run_writes_every_artifact_and_skips_what_is_unchanged(tmp_path: Path) -> None:
    out = tmp_path / "run"
    code, first, stderr = hzd_run(FAST, "-o", out)
    assert code == 0, stderr
    assert first["ran"] == ALL and first["skipped"] == []
    assert all(f"] {name}" in stderr for name in ALL)                        # one progress line per stage
    for stage in STAGES:
        assert (out / f"{stage}.h5").is_file()
    assert (out / "subject1.csv").is_file() and (out / "run.yaml").is_file()
    for stage, names in FIGURES.items():
        assert all((out / "figures" / stage / n).stat().st_size > 1000 for n in names)
    assert not list(out.rglob("*.tmp*"))
    with h5py.File(out / "optimize-phzd.h5") as h5:                          # the chain, through the artifacts
        assert artifact_inputs(h5)["fit"]["path"] == str(out / "fit-human.h5")
        assert artifact_inputs(h5)["subject"]["path"] == str(out / "subject1.csv")
    with h5py.File(out / "simulate.h5") as h5:
        assert artifact_inputs(h5)["gait"]["path"] == str(out / "optimize-phzd.h5")
    stages = {s["stage"]: s for s in first["stages"]}
    assert stages["simulate"]["summary"]["steps"] == 2 and stages["stability"]["summary"]["stable"]

    code, second, _ = hzd_run(FAST, "-o", out)
    assert code == 0 and second["ran"] == [] and second["skipped"] == ALL
    assert [s["summary"] for s in second["stages"]] == [s["summary"] for s in first["stages"]]
    result = CliRunner().invoke(hzd, ["run", str(FAST), "-o", str(out)])
    assert result.stdout.count("skipped: inputs unchanged") == len(ALL)
    code, again, _ = hzd_run(out / "run.yaml")                               # the saved config is the same run
    assert code == 0 and again["ran"] == []

    code, steps3, _ = hzd_run(edited(tmp_path, "steps3.yaml", "simulate", "steps", 3), "-o", out)
    assert code == 0 and steps3["ran"] == ["simulate", "figures/simulate"]
    code, eps, _ = hzd_run(edited(tmp_path, "eps.yaml", "optimize-phzd", "epsilon", 25.0), "-o", out)
    assert code == 0 and eps["skipped"] == ["prepare-data", "fit-human", "figures/fit-human"]

    (out / "figures" / "stability" / "stability_eigenvalues.png").unlink()
    code, figure, _ = hzd_run(edited(tmp_path, "eps.yaml", "optimize-phzd", "epsilon", 25.0), "-o", out)
    assert code == 0 and figure["ran"] == ["figures/stability"]


def test_force_runs_every_job_again(tmp_path: Path) -> None:
    """--force runs a stage and its figures although nothing changed (on a fit alone: what --force does
    does not depend on the stage, and the whole fast chain again would double the test above)."""
    config = tmp_path / "fit.yaml"
    config.write_text("fit-human: {subject: data/subject1.csv, outputs: Y1}\nfigures: {}\n")
    out = tmp_path / "out"
    jobs = ["fit-human", "figures/fit-human"]
    code, first, stderr = hzd_run(config, "-o", out)
    assert code == 0 and first["ran"] == jobs, stderr
    code, again, _ = hzd_run(config, "-o", out)
    assert code == 0 and again["skipped"] == jobs
    code, forced, _ = hzd_run(config, "-o", out, "--force")
    assert code == 0 and forced["ran"] == jobs and forced["skipped"] == []


@pytest.mark.parametrize("section, key, value, message", [
    ("fit-human", "outptus", "Y1", "key 'fit-human.outptus': unknown option"),
    ("simulat", "steps", 2, "key 'simulat': not a section of hzd run"),
    ("simulate", "steps", "two", "key 'simulate.steps': expected an integer"),
    ("simulate", "output", "elsewhere.h5", "key 'simulate.output': hzd run writes"),
    ("simulate", "gait", "other.h5", "key 'simulate.gait': hzd run sets it to the optimize-phzd artifact"),
])
def test_a_wrong_key_or_section_names_the_file_and_key_and_writes_nothing(tmp_path: Path, section: str, key: str,
                                                                         value: object, message: str) -> None:
    config = edited(tmp_path, "bad.yaml", section, key, value)
    result = CliRunner().invoke(hzd, ["run", str(config), "-o", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert f"{config}: {message}" in result.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.slow
def test_a_failing_stage_stops_the_run_with_its_message_and_keeps_the_stages_before(tmp_path: Path) -> None:
    config = tmp_path / "impossible.yaml"
    config.write_text("fit-human: {subject: data/subject1.csv, outputs: Y1}\n"
                      "optimize-phzd: {starts: 1, max-step-time: 0.0005}\n"
                      "simulate: {steps: 2}\n")
    out = tmp_path / "out"
    result = CliRunner().invoke(hzd, ["run", str(config), "-o", str(out)])
    assert result.exit_code != 0
    assert "optimize-phzd failed" in result.stderr
    assert "no start satisfied the PHZD constraints" in result.stderr and "max step time" in result.stderr
    assert (out / "fit-human.h5").is_file()
    assert not (out / "optimize-phzd.h5").exists() and not (out / "simulate.h5").exists()
    assert not list(out.rglob("*.tmp*"))
    manifest = json.loads((out / "run-manifest.json").read_text())
    assert list(manifest["stages"]) == ["fit-human"]


#: What `hzd run` of AMBER2's zhao2016 config writes, from optimize (warm start) to export and figures.
ZHAO2016_FILES = ("optimize-phzd.h5", "simulate.h5", "stability.h5", "export-trajectory.csv",
                  "figures/simulate/simulate_outputs.png")


@pytest.mark.slow
@pytest.mark.xdist_group(AMBER2_RUN)
def test_the_zhao2016_amber2_config_runs_every_stage(amber2_run) -> None:
    """configs/zhao2016_amber2.yaml: AMBER2's three-domain gait on the mean subject, every stage chained
    (the shared run of its fast variant, tests/integration/conftest.py)."""
    folder, summary = amber2_run
    assert summary["ran"] == [*STAGES[2:], "figures/optimize-phzd", "figures/simulate", "figures/stability"]
    for name in ZHAO2016_FILES:
        assert (folder / name).is_file(), name


def run_configs() -> list[Path]:
    """The shipped YAML files that are `hzd run` configurations (not gaits, not sweeps)."""
    configs = []
    for path in sorted((REPO / "configs").glob("*.yaml")):
        sections = set(load_yaml(path))
        if sections <= set(SECTIONS) and any(stage.name in sections for stage in RUN_STAGES):
            configs.append(path)
    return configs


def test_every_shipped_run_config_plans_every_stage(tmp_path: Path) -> None:
    """Every shipped run configuration is valid: each section and each job resolves (what `hzd run`
    checks before it runs anything). zhao2016_atrias.yaml's run itself is in CI: `make reproduce-fast`
    runs that gait's optimize (the same options), simulation, Poincare map (checked: stable, a computed
    map) and figures (checked: written), tests/integration/test_warm_started_optimize.py its optimize
    from the robot's start, its simulation and its export, and AMBER2's config test the chain of a
    multi-domain run."""
    configs = run_configs()
    assert {"default.yaml", "fast.yaml", "zhao2016_amber2.yaml", "zhao2016_atrias.yaml"} <= {p.name for p in configs}
    for path in configs:
        _, jobs = plan(load_yaml(path), path, RunConfig(config=path, output=tmp_path / path.stem))
        assert [j.name for j in jobs if not j.name.startswith("figures/")] == [
            stage.name for stage in RUN_STAGES if stage.name in load_yaml(path)], path.name
