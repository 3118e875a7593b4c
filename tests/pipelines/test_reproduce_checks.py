"""The reproductions' checks: a number outside its stated tolerance makes ``hzd reproduce`` fail."""

from __future__ import annotations

import math

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import HzdError
from hzd_cli.pipelines.reproduce import papers
from hzd_cli.pipelines.reproduce.checks import Check, missed_message, stable
from hzd_cli.pipelines.reproduce.config import ReproduceConfig


@pytest.mark.parametrize(("check", "passed"), [
    (Check("x", 12.0, low=12.0), True), (Check("x", 11.999, low=12.0), False),
    (stable("x", 0.999), True), (stable("x", 1.0), False), (stable("x", -0.1), False),
    (Check("x", math.nan, low=12.0), False), (Check("x", math.nan, high=1.0), False)])
def test_a_check_allows_low_up_to_below_high(check, passed):
    assert check.passed is passed


def test_the_message_names_every_missed_check_only():
    checks = [Check("speed [rad/s]", 11.0, low=12.0), stable("stable", 0.5), Check("residual", math.nan, high=1e-6)]
    message = missed_message(checks)
    assert message.startswith("2 of 3 ")
    assert "speed [rad/s] = 11, allowed >= 12" in message and "residual = nan, allowed < 1e-06" in message
    assert "stable" not in message
    assert missed_message([stable("stable", 0.5)]) is None


def fake_paper(value: float):
    def reproduce(out_dir, fast, starts):
        out_dir.mkdir(parents=True, exist_ok=True)
        return "# Fake\n", {"n": 1}, [stable("gait stable", 0.5), Check("speed [rad/s]", value, low=12.0)]
    return reproduce


def test_a_miss_fails_the_command_after_writing_the_report(tmp_path, monkeypatch):
    monkeypatch.setitem(papers.PAPERS, "ames2011", fake_paper(11.0))
    with pytest.raises(HzdError, match=r"1 of 2 .*speed \[rad/s\] = 11, allowed >= 12"):
        papers.run_reproduce(ReproduceConfig(paper="ames2011", output=tmp_path))
    report = (tmp_path / "report.md").read_text()
    assert "| speed [rad/s] | 11.0000 | >= 12 | MISSED |" in report and "1 of 2 within" in report
    result = CliRunner().invoke(hzd, ["reproduce", "ames2011", "--fast", "-o", str(tmp_path / "cli")])
    assert result.exit_code != 0 and "error: 1 of 2 reproduced numbers outside" in result.output


def test_all_within_passes_with_the_checks_in_the_summary(tmp_path, monkeypatch):
    monkeypatch.setitem(papers.PAPERS, "ames2011", fake_paper(12.5))
    result = papers.run_reproduce(ReproduceConfig(paper="ames2011", output=tmp_path))
    assert [c["passed"] for c in result.summary()["checks"]] == [True, True]
    assert "2 of 2 within" in (tmp_path / "report.md").read_text()
