"""Finite-difference Jacobians of the multi-domain problems on worker processes."""

import numpy as np
import pytest

from hzd_cli.model.optimization.human_inspired import FD_STEP
from hzd_cli.model.optimization.multi_domain import DifferenceJacobians
from tests.support.amber2 import SHIPPED_JACOBIANS, new_shipped_problem


@pytest.mark.slow
@pytest.mark.xdist_group(SHIPPED_JACOBIANS)
def test_difference_jacobians_do_not_depend_on_the_worker_count(shipped_jacobians):
    """Each column's Newton solves start from the base point's (the problem's warm starts), so the
    constraint Jacobian on 2 worker processes is the one on 1 to rounding; before, each worker
    started from the column it had evaluated last (4e-5 relative apart, measured)."""
    problem, x = new_shipped_problem()
    with DifferenceJacobians(problem, FD_STEP, 1) as jac:
        jacobians = [np.vstack(jac.both(x))]
    _, x2, *on_two = shipped_jacobians                  # the same problem's, on 2 workers (a new instance)
    assert np.array_equal(x2, x)
    jacobians.append(np.vstack(on_two))
    scale = np.maximum(np.abs(jacobians[0]), 1.0)
    assert np.max(np.abs(jacobians[1] - jacobians[0]) / scale) < 1e-9
