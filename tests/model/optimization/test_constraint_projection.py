"""Newton's projection onto an NLP's rows, the cheapest near-feasible point and IPOPT's monitor."""

from __future__ import annotations

import numpy as np
import pytest

from hzd_cli.model.optimization import near_feasible
from hzd_cli.model.optimization.constraint_projection import TOLERANCE, project
from hzd_cli.model.optimization.ipopt_solver import IpoptOptions, solve
from hzd_cli.model.optimization.near_feasible import CheapestNearFeasible
from tests.support.nlp_problems import HS071, INF


class Rows:
    """min x0 subject to rows given as numpy callables on R^2 (the projection ignores the cost)."""

    n = 2

    def __init__(self, x0, rows, jacobians, lbg, ubg, lbx=(-INF, -INF), ubx=(INF, INF)) -> None:
        self.x0, self.rows, self.jacobians = np.asarray(x0, dtype=float), rows, jacobians
        self.m = len(rows)
        self.lbg, self.ubg = np.asarray(lbg, dtype=float), np.asarray(ubg, dtype=float)
        self.lbx, self.ubx = np.asarray(lbx, dtype=float), np.asarray(ubx, dtype=float)
        self.costs: list[float] = []

    def objective(self, x):
        return float(x[0])

    def gradient(self, x):
        return np.array([1.0, 0.0])

    def constraints(self, x):
        return np.array([r(x) for r in self.rows])

    def jacobian_structure(self):
        return np.repeat(np.arange(self.m), 2), np.tile([0, 1], self.m)

    def jacobian_values(self, x):
        return np.concatenate([j(x) for j in self.jacobians])


CIRCLE = (lambda x: x @ x, lambda x: 2.0 * x)
SUM = (lambda x: x[0] + x[1], lambda x: np.ones(2))
Y = (lambda x: x[1], lambda x: np.array([0.0, 1.0]))


def test_a_point_off_a_circle_goes_to_the_nearest_point_on_it():
    nlp = Rows([2.0, 1.0], *zip(CIRCLE), lbg=[1.0], ubg=[1.0])
    p = project(nlp, nlp.x0)
    assert p.feasible and p.steps <= 6
    assert np.allclose(p.x, np.array([2.0, 1.0]) / np.sqrt(5.0), atol=1e-10)     # along the normal
    assert p.distance == pytest.approx(np.sqrt(5.0) - 1.0)


def test_only_the_inequalities_it_crosses_are_driven_to_their_bounds():
    nlp = Rows([2.0, 1.0], *zip(SUM, Y), lbg=[-INF, 0.5], ubg=[1.0, 0.5])
    p = project(nlp, nlp.x0)
    assert p.feasible and np.allclose(p.x, [0.5, 0.5])
    inside = project(nlp, np.array([0.1, 0.7]))
    assert np.allclose(inside.x, [0.1, 0.5])                # x + y <= 1 held already: left alone


def test_a_crossed_variable_bound_is_held():
    nlp = Rows([0.35, 0.9], *zip(CIRCLE), lbg=[1.0], ubg=[1.0], ubx=(0.3, INF))
    p = project(nlp, nlp.x0)
    assert p.feasible and p.x[0] == pytest.approx(0.3, abs=TOLERANCE) and p.x[1] == pytest.approx(np.sqrt(0.91))


def test_rows_no_point_meets_leave_an_infeasible_projection():
    nlp = Rows([0.5, 0.5], *zip(CIRCLE, SUM), lbg=[-INF, 3.0], ubg=[1.0, INF])
    p = project(nlp, nlp.x0)
    assert not p.feasible and p.max_violation > 0.1


def test_the_cheapest_near_feasible_point_and_the_stall():
    nlp = Rows([0.0, 0.0], *zip(SUM), lbg=[1.0], ubg=[1.0])
    watched = CheapestNearFeasible(nlp)
    for iteration, x in ((0, [5.0, 5.0]), (10, [0.7, 0.3]), (20, [0.2, 0.8 + 1e-4]), (30, [0.2, 0.8])):
        watched.stop(iteration)
        watched.constraints(np.array(x))
    assert watched.best_cost == pytest.approx(0.2) and watched.best_violation == pytest.approx(1e-4)
    assert watched.improved_at == 20 and watched.n == 2                     # the problem's own attributes
    assert not watched.stop(20 + near_feasible.STALL_ITERATIONS - 10)
    assert watched.stop(20 + near_feasible.STALL_ITERATIONS)
    polish = CheapestNearFeasible(nlp, near_feasible.POLISH_STALL_ITERATIONS)   # a warm start's shorter window
    for iteration, x in ((0, [0.7, 0.3]), (5, [0.2, 0.8])):
        polish.stop(iteration)
        polish.constraints(np.array(x))
    assert not polish.stop(5 + near_feasible.POLISH_STALL_ITERATIONS - 1)
    assert polish.stop(5 + near_feasible.POLISH_STALL_ITERATIONS) and near_feasible.POLISH_STALL_ITERATIONS < 40
    lost = CheapestNearFeasible(nlp)
    lost.constraints(np.array([5.0, 5.0]))
    assert not lost.stop(near_feasible.FIND_ITERATIONS - 10) and lost.stop(near_feasible.FIND_ITERATIONS)


def test_ipopt_stops_at_the_monitor_s_request_without_an_interrupt():
    class StopAt:
        def stop(self, iteration: int) -> bool:
            return iteration >= 2

    result = solve(HS071(), IpoptOptions(progress_every=2), monitor=StopAt())
    assert result.status == "User_Requested_Stop" and result.iterations == 2 and not result.success
    watched = CheapestNearFeasible(HS071())
    result = solve(watched, IpoptOptions(progress_every=0), monitor=watched)
    assert result.success and watched.best is not None and watched.best_cost >= result.f - 1e-6


def test_a_step_to_where_the_rows_have_no_value_ends_the_projection_at_the_last_point():
    with np.errstate(invalid="ignore"):
        log = (lambda x: np.log(x[0]), lambda x: np.array([1.0 / x[0], 0.0]))
        nlp = Rows([1.0, 0.0], *zip(log), lbg=[-10.0], ubg=[-10.0])
        p = project(nlp, nlp.x0)                      # Newton's first step goes to x0 = -9
    assert p.steps == 0 and np.array_equal(p.x, nlp.x0) and p.max_violation == pytest.approx(10.0)


def test_a_diverging_step_is_not_taken():
    cube = (lambda x: x[0] ** 3, lambda x: np.array([3.0 * x[0] ** 2, 0.0]))
    nlp = Rows([1e-3, 0.0], *zip(cube), lbg=[8.0], ubg=[8.0])      # Newton from near the flat point overshoots
    p = project(nlp, nlp.x0)
    assert p.steps == 0 and np.array_equal(p.x, nlp.x0) and not p.feasible
