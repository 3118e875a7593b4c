"""IPOPT through casadi on SparseNLP problems: answers, multipliers, failures, errors, derivatives."""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
from collections import Counter

import numpy as np
import pytest
import scipy.sparse as sp

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.model.optimization.derivative_check import check_derivatives, column_groups
from hzd_cli.model.optimization.ipopt_solver import (
    BUNDLED_LINEAR_SOLVERS,
    IpoptOptions,
    solve,
)
from hzd_cli.model.optimization.sparse_nlp import NLPResult, SparseNLP
from tests.support.nlp_problems import HS071, INF, HangingChain, PendulumSwingUp

QUIET = IpoptOptions(progress_every=0)


def stationarity(nlp: SparseNLP, result: NLPResult) -> float:
    """max |grad f + J^T lam_g + lam_x| at the result: the KKT residual, computed by us."""
    jacobian = sp.coo_matrix((nlp.jacobian_values(result.x), nlp.jacobian_structure()), shape=(nlp.m, nlp.n))
    return float(np.max(np.abs(nlp.gradient(result.x) + jacobian.T @ result.lam_g + result.lam_x)))


class Box:
    """min |x - c|^2 on [-1, 2]^5 with no constraints: the solution is clip(c, -1, 2)."""

    n, m = 5, 0
    c = np.array([-2.0, 0.5, 3.0, 1.0, -0.5])

    def __init__(self) -> None:
        self.x0 = np.zeros(5)
        self.lbx, self.ubx = np.full(5, -1.0), np.full(5, 2.0)
        self.lbg = self.ubg = np.zeros(0)

    def objective(self, x):
        return float(np.sum((x - self.c) ** 2))

    def gradient(self, x):
        return 2.0 * (x - self.c)

    def constraints(self, x):
        return np.zeros(0)

    def jacobian_structure(self):
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)

    def jacobian_values(self, x):
        return np.zeros(0)


class Disjoint:
    """x^2 + y^2 <= 1 and x + y >= 3: no point satisfies both."""

    n, m = 2, 2

    def __init__(self) -> None:
        self.x0 = np.array([0.5, 0.5])
        self.lbx, self.ubx = np.full(2, -INF), np.full(2, INF)
        self.lbg, self.ubg = np.array([-INF, 3.0]), np.array([1.0, INF])

    def objective(self, x):
        return float(x[0])

    def gradient(self, x):
        return np.array([1.0, 0.0])

    def constraints(self, x):
        return np.array([x @ x, x[0] + x[1]])

    def jacobian_structure(self):
        return np.array([0, 0, 1, 1]), np.array([0, 1, 0, 1])

    def jacobian_values(self, x):
        return np.array([2 * x[0], 2 * x[1], 1.0, 1.0])


class Recording:
    """A problem that records every call (method, x) and can fail on the k-th call of one method."""

    def __init__(self, nlp: SparseNLP, fail: str = "", on_call: int = 0, error: BaseException | None = None) -> None:
        self.nlp, self.fail, self.on_call, self.error = nlp, fail, on_call, error
        self.n, self.m, self.x0 = nlp.n, nlp.m, nlp.x0
        self.lbx, self.ubx, self.lbg, self.ubg = nlp.lbx, nlp.ubx, nlp.lbg, nlp.ubg
        self.calls: list[tuple[str, bytes]] = []

    def call(self, method: str, x: np.ndarray):
        self.calls.append((method, x.tobytes()))
        if method == self.fail and sum(name == method for name, _ in self.calls) == self.on_call:
            raise self.error
        return getattr(self.nlp, method)(x)

    def objective(self, x):
        return self.call("objective", x)

    def gradient(self, x):
        return self.call("gradient", x)

    def constraints(self, x):
        return self.call("constraints", x)

    def jacobian_structure(self):
        return self.nlp.jacobian_structure()

    def jacobian_values(self, x):
        return self.call("jacobian_values", x)


def test_hs071_reaches_the_known_optimum():
    result = solve(HS071(), QUIET)
    assert result.status == "Solve_Succeeded" and result.success
    assert result.f == pytest.approx(17.0140173, rel=1e-7)
    assert np.allclose(result.x, [1.0, 4.7429994, 3.8211503, 1.3794082], atol=1e-6)
    assert result.check() is result
    # x0 >= 1 and x0 x1 x2 x3 >= 25 are active, |x|^2 = 40 holds: their multipliers are nonzero.
    assert result.lam_x[0] < -1e-3 and result.lam_g[0] < -1e-3 and abs(result.lam_g[1]) > 1e-3
    assert np.all(np.abs(result.lam_x[1:]) < 1e-6)
    assert stationarity(HS071(), result) < 1e-6
    assert 0 < result.iterations < 30 and result.evaluations["jacobian_values"] >= result.iterations


def test_pattern_order_is_the_problem_s_own():
    """The Jacobian's entries may come in any COO order (casadi stores them by column)."""
    shuffled = HS071()
    permutation = np.random.default_rng(1).permutation(8)
    rows, cols = HS071().jacobian_structure()
    shuffled.jacobian_structure = lambda: (rows[permutation], cols[permutation])
    shuffled.jacobian_values = lambda x: HS071().jacobian_values(x)[permutation]
    reference, result = solve(HS071(), QUIET), solve(shuffled, QUIET)
    assert result.iterations == reference.iterations
    assert np.array_equal(result.x, reference.x)


def test_bounds_active_at_the_solution_with_their_multipliers():
    result = solve(Box(), QUIET).check()
    assert result.success
    assert np.allclose(result.x, [-1.0, 0.5, 2.0, 1.0, -0.5], atol=1e-8)
    # grad f + lam_x = 0: -2 at the active lower bound, +2 at the active upper one, 0 inside.
    assert np.allclose(result.lam_x, [-2.0, 0.0, 2.0, 0.0, 0.0], atol=1e-6)
    assert result.g.shape == (0,) and result.max_violation == 0.0


def test_infeasible_problem_is_reported_and_check_raises():
    result = solve(Disjoint(), QUIET)
    assert result.status == "Infeasible_Problem_Detected" and not result.success
    assert result.max_violation > 0.1
    with pytest.raises(InfeasibleError, match="Infeasible_Problem_Detected") as error:
        result.check()
    assert set(error.value.residuals) <= {"g[0]", "g[1]"} and error.value.residuals
    assert "contradictory" in error.value.hint


def test_check_counts_bound_violations_too():
    result = solve(Box(), QUIET)
    result.x[2] = 2.5
    result.__post_init__()
    assert result.worst == ("x", 2) and result.max_violation == pytest.approx(0.5)
    with pytest.raises(InfeasibleError, match=r"x\[2\] = 2.5"):
        result.check()
    assert result.check(tolerance=0.6) is result


def test_collocation_problem_of_5000_variables_is_solved_to_tolerance():
    nlp = PendulumSwingUp(1667, torque=6.0, power=20.0)
    assert (nlp.n, nlp.m) == (5001, 4999)
    result = solve(nlp, QUIET).check(tolerance=1e-8)
    assert result.status == "Solve_Succeeded"
    assert stationarity(nlp, result) < 1e-6
    theta, omega, u = nlp.split(result.x)
    # The power limit |u omega| <= 20 binds somewhere; its multipliers carry the sign of the bound.
    power = result.g[-nlp.nodes:]
    binding = np.abs(power) > 20.0 - 1e-6
    assert binding.any()
    assert np.all(np.sign(result.lam_g[-nlp.nodes:][binding]) == np.sign(power[binding]))
    assert theta[-1] == pytest.approx(np.pi) and omega[-1] == pytest.approx(0.0, abs=1e-12)
    assert result.evaluations["jacobian_values"] <= result.iterations + 2


def test_hanging_chain_is_the_catenary():
    nlp = HangingChain(30)
    result = solve(nlp, QUIET).check()
    nodes = nlp.points(result.x)
    start = nlp.points(nlp.x0)
    assert np.max(np.abs(nodes[:, 1] - nlp.catenary(nodes[:, 0]))) < 1e-3
    assert np.max(np.abs(start[:, 1] - nlp.catenary(start[:, 0]))) > 0.1
    assert stationarity(nlp, result) < 1e-6


@pytest.mark.parametrize("make", [HS071, lambda: HangingChain(30)])
def test_no_problem_method_is_called_twice_at_one_point(make):
    nlp = Recording(make())
    result = solve(nlp, IpoptOptions(progress_every=1))
    repeated = [call for call, count in Counter(nlp.calls).items() if count > 1]
    assert result.success and not repeated
    assert sum(result.evaluations.values()) == len(nlp.calls)


def test_a_problem_error_comes_out_as_itself(capsys):
    class ModelError(Exception):
        pass

    nlp = Recording(HS071(), fail="constraints", on_call=3, error=ModelError("contact force negative at node 7"))
    with pytest.raises(ModelError, match="contact force negative at node 7"):
        solve(nlp, QUIET)
    # IPOPT stopped at the failure: no evaluation after it, and nothing printed by casadi
    # (no traceback of its own, no warning about the interrupt that stopped IPOPT).
    assert nlp.calls[-1][0] == "constraints"
    assert capsys.readouterr().err == ""


def test_a_wrong_output_shape_is_named():
    nlp = HS071()
    nlp.gradient = lambda x: np.zeros(3)
    with pytest.raises(ValueError, match=r"gradient returned shape \(3,\), expected \(4,\)"):
        solve(nlp, QUIET)


def test_keyboard_interrupt_in_a_callback_propagates(capsys):
    nlp = Recording(HS071(), fail="gradient", on_call=4, error=KeyboardInterrupt())
    with pytest.raises(KeyboardInterrupt):
        solve(nlp, QUIET)
    assert nlp.calls[-1][0] == "gradient"
    assert capsys.readouterr().err == ""


@pytest.fixture
def default_sigint():
    """Python's own SIGINT handler for the test (it raises KeyboardInterrupt), whatever an earlier
    test in this process left installed, and the previous one back afterwards."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def test_ctrl_c_during_the_solve_propagates(default_sigint):
    """A real SIGINT, arriving whenever it does (in IPOPT or in a callback)."""
    slow = PendulumSwingUp(200, torque=6.0, power=20.0)
    objective = slow.objective
    slow.objective = lambda x: (time.sleep(0.002), objective(x))[1]
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            solve(slow, IpoptOptions(progress_every=0, max_iter=100000, tol=1e-14, max_seconds=20.0))
    finally:
        timer.cancel()
    assert time.perf_counter() - started < 5.0


def test_an_interrupt_swallowed_inside_a_callback_still_stops_the_solve(default_sigint):
    """A SIGINT whose KeyboardInterrupt something catches (a library that catches BaseException, as
    trimesh does around its imports) is raised again by the next callback: the solve stops there."""
    nlp = PendulumSwingUp(60)
    objective, calls = nlp.objective, [0]

    def swallowing(x):
        calls[0] += 1
        if calls[0] == 3:
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.01)
            except KeyboardInterrupt:
                pass
        return objective(x)

    nlp.objective = swallowing
    with pytest.raises(KeyboardInterrupt):
        solve(nlp, QUIET)
    assert calls[0] == 3


def test_progress_lines_go_to_the_logger(caplog):
    with caplog.at_level(logging.INFO, logger="hzd_cli.model.optimization.ipopt_solver"):
        result = solve(HS071(), IpoptOptions(progress_every=3))
    lines = [r.getMessage() for r in caplog.records if r.getMessage().startswith("ipopt iter")]
    assert [int(line.split()[2]) for line in lines] == list(range(0, result.iterations + 1, 3))
    first = lines[0].split()
    assert first[first.index("inf_pr") + 1] == "1.12e+01"      # IPOPT's own first line for HS071
    assert "Solve_Succeeded" in caplog.records[-1].getMessage()
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="hzd_cli.model.optimization.ipopt_solver"):
        solve(HS071(), QUIET)
    assert not [r for r in caplog.records if r.getMessage().startswith("ipopt iter")]


@pytest.mark.parametrize("linear_solver", BUNDLED_LINEAR_SOLVERS)
def test_bundled_linear_solvers_work(linear_solver):
    result = solve(HS071(), IpoptOptions(progress_every=0, linear_solver=linear_solver))
    assert result.success and result.f == pytest.approx(17.0140173, rel=1e-7)


def test_missing_linear_solver_and_bad_options_are_config_errors():
    with pytest.raises(ConfigError, match="ma27") as error:
        solve(HS071(), IpoptOptions(progress_every=0, linear_solver="ma27"))
    assert "mumps" in error.value.hint
    with pytest.raises(ConfigError, match="rejected"):
        solve(HS071(), IpoptOptions(progress_every=0, extra={"no_such_option": 1}))


def test_limits_stop_the_solve():
    result = solve(HangingChain(30), IpoptOptions(progress_every=0, max_iter=5))
    assert result.status == "Maximum_Iterations_Exceeded" and result.iterations == 5 and not result.success
    started = time.perf_counter()
    result = solve(PendulumSwingUp(400), IpoptOptions(progress_every=0, max_seconds=0.2, tol=1e-14))
    assert result.status == "Maximum_WallTime_Exceeded" and time.perf_counter() - started < 2.0


def test_inconsistent_problems_are_refused():
    duplicated = HS071()
    duplicated.jacobian_structure = lambda: (np.array([0, 0, 1]), np.array([1, 1, 2]))
    with pytest.raises(ValueError, match=r"\(row 0, col 1\) appears more than once"):
        solve(duplicated, QUIET)
    empty = HS071()
    empty.lbx = np.array([1.0, 1.0, 6.0, 1.0])
    with pytest.raises(ValueError, match=r"lbx\[2\] > ubx\[2\]"):
        solve(empty, QUIET)


def test_derivative_check_passes_correct_derivatives():
    nlp = PendulumSwingUp(60)
    x = nlp.x0 + 0.1 * np.random.default_rng(0).standard_normal(nlp.n)
    assert check_derivatives(nlp, x).error < 1e-7
    assert check_derivatives(HS071()).error < 1e-7


def test_derivative_check_finds_a_wrong_jacobian_entry():
    nlp = PendulumSwingUp(60)
    rows, cols = nlp.jacobian_structure()
    values = nlp.jacobian_values
    wrong = 123
    nlp.jacobian_values = lambda x: values(x) + 1e-3 * (np.arange(rows.size) == wrong)
    x = nlp.x0 + 0.1 * np.random.default_rng(0).standard_normal(nlp.n)
    found = check_derivatives(nlp, x)
    assert (found.row, found.col) == (rows[wrong], cols[wrong]) and found.in_pattern
    assert found.error == pytest.approx(1e-3 / max(1.0, abs(found.difference)), rel=1e-3)


def test_derivative_check_finds_an_entry_missing_from_the_pattern():
    nlp = PendulumSwingUp(60)
    rows, cols = nlp.jacobian_structure()
    values = nlp.jacobian_values
    keep = np.arange(rows.size) != 200                # an entry of an omega defect
    nlp.jacobian_structure = lambda: (rows[keep], cols[keep])
    nlp.jacobian_values = lambda x: values(x)[keep]
    x = nlp.x0 + 0.1 * np.random.default_rng(0).standard_normal(nlp.n)
    found = check_derivatives(nlp, x, gradient=False)
    assert (found.row, found.col, found.in_pattern) == (rows[200], cols[200], False)


def test_derivative_check_finds_a_wrong_gradient_entry():
    nlp = PendulumSwingUp(60)
    gradient = nlp.gradient
    nlp.gradient = lambda x: gradient(x) + 0.01 * (np.arange(nlp.n) == 47)
    found = check_derivatives(nlp, nlp.x0 + 0.1)
    assert (found.row, found.col) == (None, 47) and found.error > 1e-3


def test_column_groups_share_no_row():
    nlp = PendulumSwingUp(60)
    rows, cols = nlp.jacobian_structure()
    groups = column_groups(rows, cols, nlp.m, nlp.n)
    assert sorted(np.concatenate(groups)) == list(range(nlp.n))
    for group in groups:
        in_group = np.isin(cols, group)
        assert len(set(rows[in_group])) == in_group.sum()
    assert len(groups) <= 6                           # the defects couple two nodes of 3 variables
