"""Fixtures of the chained-stage tests: one `hzd run` of AMBER2's zhao2016 configuration for its users."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.amber2 import AMBER2_RUN_STEPS
from tests.support.paths import REPO
from tests.support.sweep import FAST_STABILITY


@pytest.fixture(scope="session")
def amber2_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    """`hzd run` of the fast variant of configs/zhao2016_amber2.yaml from the repository root (the
    configs name their data relative to it, as `make demo` runs them), with `--json`: its output
    folder and summary. The variant is the config with AMBER2_RUN_STEPS steps and the fast sweep's Poincare
    map (tests/support/sweep.py); its optimize is the config's: AMBER2's collocation from the robot
    YAML's design of the mean subject (eps = 20), which both its users check. They are in the xdist
    group ``AMBER2_RUN`` (tests/support/amber2.py; `make test` runs `--dist loadgroup`), so one
    worker runs it once."""
    out = tmp_path_factory.mktemp("zhao2016_amber2")
    config = yaml.safe_load((REPO / "configs" / "zhao2016_amber2.yaml").read_text())
    config["simulate"]["steps"] = AMBER2_RUN_STEPS
    config["stability"] = {**config["stability"], **FAST_STABILITY}
    fast = out.parent / "zhao2016_amber2_fast.yaml"
    fast.write_text(yaml.safe_dump(config, sort_keys=False))
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(REPO)
        result = CliRunner().invoke(hzd, ["run", str(fast), "-o", str(out), "--json"])
    assert result.exit_code == 0, result.stderr
    return out, json.loads(result.stdout)
