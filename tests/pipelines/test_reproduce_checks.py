"""The reproductions' checks: a number outside its stated tolerance makes ``hzd reproduce`` fail."""

from __future__ import annotations

import math

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import HzdError
from hzd_cli.pipelines.reproduce import papers
from hzd_cli.pipelines.reproduce.checks import Check, missed_message, quotes, stable
from hzd_cli.pipelines.reproduce.config import ReproduceConfig


@pytest.mark.parametrize(("check", "passed"), [
    (Check("x", 12.0, low=12.0), True), (Check("x", 11.999, low=12.0), False),
    (stable("x", 0.999), True), (stable("x", 1.0), False), (stable("x", -0.1), False),
    (Check("x", math.nan, low=12.0), False), (Check("x", math.nan, high=1.0), False)])
def test_a_check_allows_low_up_to_below_high(check, passed):
    assert check.passed is passed


def test_a_quote_check_misses_unless_the_report_has_every_quoted_string():
    text = "| subject | cost (11) |\n| paper S1 | 0.2152 |"
    assert quotes("Table 2", text, ["| paper S1 |", "0.2152"]).passed
    assert not quotes("Table 2", text, ["| paper S1 |", "0.2153"]).passed
    assert not quotes("Table 2", text.replace("paper S1", "paper S2"), ["| paper S1 |", "0.2152"]).passed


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


def test_zhao2016s_outcome_checks_miss_what_the_fast_run_must_have_written(tmp_path):
    """The checks that hold what the fast zhao2016 reproduction must produce besides the paper's numbers
    (CI's `make reproduce-fast` enforces them): each passes on a complete run and misses when its part
    is absent."""
    from hzd_cli.pipelines.reproduce.zhao2016 import outcome_checks
    summary = {"amber2_success": True, "amber2_error": None, "amber2_max_eigenvalue": 0.13, "atrias_success": True,
               "atrias_steps": 3, "atrias_max_eigenvalue": 0.76, "atrias_perturbed_step_errors": [1e-3] * 30}
    text = "| 0.1327 | 3.422e-09 |\n| max Poincare eigenvalue magnitude (eps = 100, Zhao's gain) | 0.7568 | 0.7135 |"
    files = ["amber2/amber2_gait.yaml", "figures/amber2/simulate/simulate_outputs.png",
             "figures/atrias/optimize/optimize_com_paths.png", "figures/atrias/perturbed/simulate_outputs.png"]
    for name in files:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_bytes(b"x" * 10_001)
    assert all(c.passed for c in outcome_checks(tmp_path, summary, text, 3))
    for key, value in [("amber2_success", False), ("amber2_error", "simulate: fell"), ("amber2_max_eigenvalue", 0.0),
                       ("atrias_success", False), ("atrias_steps", 2), ("atrias_max_eigenvalue", math.nan),
                       ("atrias_perturbed_step_errors", [1e-3] * 29)]:
        assert sum(not c.passed for c in outcome_checks(tmp_path, summary | {key: value}, text, 3)) == 1, key
    assert sum(not c.passed for c in outcome_checks(tmp_path, summary, text.replace("0.7135", "0.71"), 3)) == 1
    (tmp_path / files[2]).write_bytes(b"x" * 10_000)                  # not above 10 kB
    (tmp_path / files[0]).unlink()
    assert sum(not c.passed for c in outcome_checks(tmp_path, summary, text, 3)) == 2
