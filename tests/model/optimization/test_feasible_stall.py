"""The SLSQP callback that stops a solver wandering off its best feasible point."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from hzd_cli.model.optimization import feasible_stall
from hzd_cli.model.optimization.feasible_stall import FeasibleStall


def test_it_stops_after_stall_iterations_without_a_cheaper_feasible_point_and_returns_the_best():
    """Iterates: infeasible ones never count; a feasible cost 1.0, then STALL iterates that are worse or
    infeasible stop the solver, and the best one is what the result holds."""
    cost = lambda x: float(x[0])                         # noqa: E731
    violation = lambda x: float(abs(x[1]))               # noqa: E731
    watch = FeasibleStall(cost, violation, 1e-8)
    watch(np.array([0.5, 1e-3]))                         # cheaper but infeasible: ignored, no count
    watch(np.array([1.0, 0.0]))
    for k in range(feasible_stall.STALL - 1):
        watch(np.array([1.0 + k, 0.0]) if k % 2 else np.array([0.9, 1e-2]))
    with pytest.raises(StopIteration):
        watch(np.array([2.0, 0.0]))

    class Result:
        x, fun, success, message = np.array([0.9, 1e-2]), 0.9, False, "`callback` raised `StopIteration`."
    watch.apply(Result)
    assert Result.x.tolist() == [1.0, 0.0] and Result.fun == 1.0 and Result.success
    assert "no cheaper feasible point" in Result.message


def test_a_converging_slsqp_run_is_left_as_scipy_returns_it():
    """On a well-posed problem SLSQP converges before any stall: the callback changes nothing."""
    def violation(x):
        return float(abs(x[0] + x[1] - 1.0))
    watch = FeasibleStall(lambda x: float(x @ x), violation, 1e-10)
    sol = minimize(lambda x: x @ x, np.array([3.0, -1.0]), jac=lambda x: 2 * x, method="SLSQP", callback=watch,
                   constraints=[{"type": "eq", "fun": lambda x: x[0] + x[1] - 1.0}], options={"ftol": 1e-14})
    watch.apply(sol)
    assert sol.success and sol.x == pytest.approx([0.5, 0.5], abs=1e-8)


def test_a_stopped_run_whose_last_iterate_is_as_good_counts_as_a_success():
    """The stop can come at a feasible iterate no worse than the best: the result keeps it and succeeds."""
    watch = FeasibleStall(lambda x: float(x[0]), lambda x: 0.0, 1e-8)
    watch(np.array([1.0]))
    with pytest.raises(StopIteration):
        for _ in range(feasible_stall.STALL):
            watch(np.array([1.0]))

    class Result:
        x, fun, success, message = np.array([1.0]), 1.0, False, "`callback` raised `StopIteration`."
    watch.apply(Result)
    assert Result.success and Result.x.tolist() == [1.0] and "no cheaper feasible point" in Result.message
