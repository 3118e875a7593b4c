"""The fast variants of the paper reproductions, through the CLI as `make reproduce-*` runs them.

Zhao 2016's fast reproduction is not run here: CI's `make reproduce-fast` (`.ci/run`) runs it and fails
when any of its checks misses, which hold everything a test of it asserted (hzd_cli/pipelines/reproduce/
zhao2016.py, :func:`~hzd_cli.pipelines.reproduce.zhao2016.outcome_checks`); running it here too took
5-7 min of the suite's worker time.
"""

import json

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd

#: Every test here takes more than 10 s (docs/testing.md).
pytestmark = pytest.mark.slow


@pytest.mark.parametrize("paper", ["ames2011", "jiang2012"])
def test_fast_reproduction_writes_a_report_with_the_papers_numbers(paper, tmp_path):
    result = CliRunner().invoke(hzd, ["reproduce", paper, "--fast", "-o", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["all_stable"]
    text = (tmp_path / "report.md").read_text()
    assert "paper" in text and "| subject" in text or "| Y" in text
    if paper == "ames2011":
        assert summary["non_hzd_first_step_speed"] > 12.0            # Ames Sect. 4: more than 12 rad/s
        assert "paper S1" in text and "0.2152" in text             # Table 2's cost of subject 1
    else:
        assert summary["ranking"][0] == "Y6"                        # Jiang Table III: Y6 has the lowest cost
        assert "1.5300" in text

