"""The fast variants of the paper reproductions, through the CLI as `make reproduce-*` runs them."""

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


def test_fast_zhao2016_reproduction_simulates_and_checks_amber2(tmp_path):
    """AMBER2 from the shipped solution: constraints to 1e-6, three admissible steps, stable, the
    correlations and figures of Fig. 11a-b; the SLIP gait beside it; the paper's eigenvalues quoted."""
    result = CliRunner().invoke(hzd, ["reproduce", "zhao2016", "--fast", "-o", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["amber2_success"] and summary["amber2_error"] is None
    assert 0.0 < summary["amber2_max_eigenvalue"] < 1.0
    assert summary["amber2_correlations"]["p_hip_lin"] > 0.99
    text = (tmp_path / "report.md").read_text()
    assert "3.422e-09" in text and "0.7135" in text                  # Zhao Ex. 13 and Ex. 14
    assert (tmp_path / "figures" / "amber2" / "simulate" / "simulate_outputs.png").stat().st_size > 10_000
    assert (tmp_path / "amber2" / "amber2_gait.yaml").is_file()
    # ATRIAS from its shipped gait: solved, three steps, eigenvalues, Fig. 11c (perturbed) and 11d (CoM)
    assert summary["atrias_success"] and summary["atrias_steps"] == 3 and 0.0 < summary["atrias_max_eigenvalue"] < 1.0
    assert summary["atrias_contraction"] < 1.0        # the check perturbs in the Jacobian's own chart
    assert summary["atrias_max_eigenvalue_eps100"] > 0.0 and "eps = 100, Zhao's gain" in text
    errors = summary["atrias_perturbed_step_errors"]                   # Fig. 11c: the outputs converge
    assert len(errors) == 30 and errors[-1] < 0.05 * max(errors)
    figures = tmp_path / "figures" / "atrias"
    assert (figures / "optimize" / "optimize_com_paths.png").stat().st_size > 10_000
    assert (figures / "perturbed" / "simulate_outputs.png").stat().st_size > 10_000
