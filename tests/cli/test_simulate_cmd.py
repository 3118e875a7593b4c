"""hzd simulate as a user calls it: outputs that do not determine the inputs, and PD tracking
without a matching trajectory, are one clear error, and no artifact is written."""

from pathlib import Path

import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.amber2 import SHIPPED_GAIT


def test_dependent_outputs_are_reported_as_a_singular_decoupling_matrix(tmp_path):
    """p_hip_lin is a combination of theta_sf and theta_sk: with both, the outputs are not independent."""
    from click.testing import CliRunner

    from hzd_cli.cli.main import hzd
    gait = tmp_path / "dependent.yaml"
    gait.write_text("params: ames_s1\nepsilon: 20\nvelocity_output: p_hip_lin\nv_hip: 1.0\noutputs:\n"
                    "  theta_sf: {function: cwf, params: [0.3, 8.0, 0.1, 1.0, -0.05]}\n"
                    "  theta_sk: {function: cwf, params: [-0.2, 9.0, 0.8, 11.0, 0.23]}\n"
                    "  theta_nsk: {function: cwf, params: [-0.3, 9.0, 0.4, -0.3, 0.55]}\n")
    out = tmp_path / "sim.h5"
    result = CliRunner().invoke(hzd, ["simulate", str(gait), "-o", str(out)])
    assert result.exit_code != 0
    assert "decoupling matrix" in result.output and "single_support" in result.output
    assert not out.exists()


def test_pd_needs_a_matching_trajectory(gait, tmp_path):
    result = CliRunner().invoke(hzd, ["simulate", str(gait), "--controller", "pd", "-o", str(tmp_path / "x.h5")])
    assert result.exit_code != 0 and "--trajectory" in result.output
    assert not (tmp_path / "x.h5").exists()


def test_pd_tracking_refuses_a_trajectory_of_another_cycle(tmp_path: Path):
    """A single-domain trajectory cannot drive a three-domain gait: one error naming the file, no artifact."""
    traj = tmp_path / "amber2.yaml"
    assert CliRunner().invoke(hzd, ["export-trajectory", str(SHIPPED_GAIT), "--format", "yaml",
                                    "-o", str(traj)]).exit_code == 0
    data = yaml.safe_load(traj.read_text())
    data["domains"] = ["a", "b", "c"]
    traj.write_text(yaml.safe_dump(data))
    out = tmp_path / "pd.h5"
    result = CliRunner().invoke(hzd, ["simulate", str(SHIPPED_GAIT), "--controller", "pd", "--trajectory", str(traj),
                                      "-o", str(out)])
    assert result.exit_code != 0 and str(traj) in result.output and "domains" in result.output
    assert not out.exists()
