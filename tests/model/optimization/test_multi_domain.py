"""Finite-difference Jacobians of the multi-domain problems on worker processes."""

import numpy as np
import pytest

from hzd_cli.model.optimization.human_inspired import FD_STEP
from hzd_cli.model.optimization.multi_domain import _perturbed_constraints
from tests.support.amber2 import SHIPPED_JACOBIANS, new_shipped_problem

#: The columns recomputed here, in reverse order: every sixth of the 60 (a column that inherited the
#: Newton starts of the one evaluated before it would differ).
COLUMNS = list(range(59, -1, -6))


@pytest.mark.slow
@pytest.mark.xdist_group(SHIPPED_JACOBIANS)
def test_difference_jacobians_do_not_depend_on_the_worker_count(shipped_jacobians):
    """Each column's Newton solves start from the base point's (the problem's warm starts), so the
    constraint Jacobian on 2 worker processes is, column by column, the one this process computes
    in another order to rounding; before, each worker started from the column it had evaluated last
    (4e-5 relative apart, measured)."""
    problem, x = new_shipped_problem()
    _, x2, *on_two = shipped_jacobians                  # the same problem's, on 2 workers (a new instance)
    assert np.array_equal(x2, x) and x.size == 60
    f0 = np.concatenate([problem.equalities(x), problem.inequalities(x)])
    warm = problem.warm_starts()
    two = np.vstack(on_two)
    for k in COLUMNS:
        h = FD_STEP * max(1.0, abs(x[k]))
        column = (_perturbed_constraints(problem, (x, k, h, warm)) - f0) / h
        scale = np.maximum(np.abs(column), 1.0)
        assert np.max(np.abs(two[:, k] - column) / scale) < 1e-9, k
