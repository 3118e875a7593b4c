"""Fixtures of the chained-stage tests: one `hzd run` of AMBER2's zhao2016 configuration for its users."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.paths import REPO


@pytest.fixture(scope="session")
def amber2_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    """`hzd run configs/zhao2016_amber2.yaml --json` from the repository root (the configs name their
    data relative to it, as `make demo` runs them): its output folder and summary. The run's optimize
    is AMBER2's warm start (the mean subject, eps = 10, the shipped gait, no cost phase), which both
    its users check; they are in the xdist group ``AMBER2_RUN`` (tests/support/amber2.py; `make test`
    runs `--dist loadgroup`), so one worker runs it once."""
    out = tmp_path_factory.mktemp("zhao2016_amber2")
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(REPO)
        result = CliRunner().invoke(hzd, ["run", str(REPO / "configs" / "zhao2016_amber2.yaml"), "-o", str(out),
                                          "--json"])
    assert result.exit_code == 0, result.stderr
    return out, json.loads(result.stdout)

