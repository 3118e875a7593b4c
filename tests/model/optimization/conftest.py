"""Fixtures of the optimizer tests: the difference Jacobians of AMBER2's HIO problem at its shipped gait."""

import pytest

from hzd_cli.model.optimization.human_inspired import FD_STEP
from hzd_cli.model.optimization.multi_domain import DifferenceJacobians
from tests.support.amber2 import new_shipped_problem


@pytest.fixture(scope="session")
def shipped_jacobians():
    """The HIO problem of the mean subject (a new instance), beta of the shipped solution, and the
    constraints' difference Jacobians there (equalities, inequalities) on 2 worker processes. Its
    tests are in the xdist group ``SHIPPED_JACOBIANS`` (`make test` runs `--dist loadgroup`), so that one
    worker computes it once for them."""
    problem, x = new_shipped_problem()
    with DifferenceJacobians(problem, FD_STEP, 2) as jac:
        Je, Ji = jac.both(x)
    return problem, x, Je, Ji
