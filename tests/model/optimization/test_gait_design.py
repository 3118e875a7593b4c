"""GaitDesign's account of its solve: converged only where IPOPT met its optimality test."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.model.optimization.gait_design import GaitDesign


@pytest.mark.parametrize("status, converged", [
    ("Solve_Succeeded", True),
    ("Solved_To_Acceptable_Level; refined onto 16,16,16 intervals", True),
    ("stopped: no cheaper near-feasible point in 40 iterations; its cheapest near-feasible point (cost 6.3, "
     "violation 8.1e-04) projected onto the rows in 2 Newton steps", False),
    ("Maximum_Iterations_Exceeded; refined onto 16,16,16 intervals", False),
    ("start", False),
])
def test_converged_reads_ipopts_own_status_before_what_followed_it(status, converged):
    design = GaitDesign(None, np.zeros(2), 1.0, "cost", {}, [], status, 10, 1.0, (1, 1, 1), np.zeros(1))
    assert design.converged is converged
