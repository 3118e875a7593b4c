"""IPOPT on a :class:`~hzd_cli.model.optimization.sparse_nlp.SparseNLP`, through the IPOPT bundled in casadi.

The problem stays numpy: four ``casadi.Callback`` objects hand IPOPT the objective, its
gradient, the constraints and their sparse Jacobian, each through casadi's copy-free buffer
interface. The Jacobian's pattern is the problem's, passed once as a casadi Sparsity (column
compressed: the values are permuted from the problem's COO order) and checked against the
pattern of the Jacobian function casadi builds. The Hessian is IPOPT's limited-memory
(L-BFGS) approximation: only first derivatives exist.

Each problem method is called at most once per point: IPOPT asks for f at a trial point,
casadi for f again with the gradient, and so on; the answers are cached on the last x, by value.

A monitor (:class:`Monitor`, e.g. :mod:`~hzd_cli.model.optimization.near_feasible`) is asked at the
iteration callback whether to stop; a stop it asks for ends with IPOPT's User_Requested_Stop, returned
as a result like any other status (a Ctrl-C that casadi catches itself has the same status, and raises).

Errors: an exception raised by the problem (or a KeyboardInterrupt, Ctrl-C) inside a callback
is kept, IPOPT is stopped at once (casadi's interrupt path), and :func:`solve` re-raises the
exception itself, not a casadi RuntimeError. Code inside a callback may catch the KeyboardInterrupt
of a SIGINT (a library that catches BaseException): so in the main thread the SIGINT handler also
keeps the exception it raises, and the next callback or the end of :func:`solve` raises it again.
"""

from __future__ import annotations

import contextlib
import logging
import signal
import sys
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

import casadi
import numpy as np

from hzd_cli.errors import ConfigError
from hzd_cli.model.optimization.sparse_nlp import (
    NLPResult,
    SparseNLP,
    checked_structure,
)

logger = logging.getLogger(__name__)

#: Linear solvers the casadi wheel's IPOPT can load without further libraries (the HSL ones,
#: ma27 ... ma97, and pardiso need a separately installed library).
BUNDLED_LINEAR_SOLVERS = ("mumps", "spral")

#: IPOPT statuses that mean convergence.
CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")

#: IPOPT options (``IpoptOptions.extra``) for a nearly feasible start: a small barrier parameter and
#: bounds pushed in little, so that the first iterations do not move the start away from the
#: constraints it meets (IPOPT's warm-start advice, Wachter and Biegler 2006 Sect. 3.6).
WARM_START = {"mu_init": 1e-6, "bound_push": 1e-8, "bound_frac": 1e-8, "slack_bound_push": 1e-8,
              "slack_bound_frac": 1e-8}

METHODS = ("objective", "gradient", "constraints", "jacobian_values")


@dataclass(frozen=True)
class IpoptOptions:
    """The IPOPT options a user sets; anything else goes into ``extra`` by IPOPT's name.

    Attributes:
        tol: Convergence tolerance on IPOPT's scaled optimality error.
        constr_viol_tol: Largest absolute constraint violation at convergence; also the
            tolerance of :meth:`NLPResult.check`. Tighter than IPOPT's 1e-4 default because
            gait constraints (periodicity, impacts) must hold to integrator accuracy.
        acceptable_tol: Tolerance of IPOPT's 'acceptable' stop.
        max_iter: Iteration limit.
        max_seconds: Wall-time limit [s] (IPOPT's max_wall_time), None for none.
        limited_memory_max_history: Pairs kept by the L-BFGS Hessian approximation.
        mu_strategy: 'monotone' (IPOPT's default) or 'adaptive' barrier update.
        nlp_scaling_method: 'gradient-based' or 'none' ('equilibration-based' needs HSL's mc19,
            which casadi does not bundle).
        linear_solver: One of :data:`BUNDLED_LINEAR_SOLVERS`, or an HSL one if installed.
        print_level: IPOPT's own output, 0 (none) to 12; our progress goes through logging.
        progress_every: Log one progress line every this many iterations (0: none).
        extra: Any other IPOPT option, e.g. {'bound_push': 1e-6}.
    """

    tol: float = 1e-8
    constr_viol_tol: float = 1e-6
    acceptable_tol: float = 1e-6
    max_iter: int = 3000
    max_seconds: float | None = None
    limited_memory_max_history: int = 6
    mu_strategy: str = "monotone"
    nlp_scaling_method: str = "gradient-based"
    linear_solver: str = "mumps"
    print_level: int = 0
    progress_every: int = 10
    extra: dict[str, Any] = field(default_factory=dict)

    def ipopt(self) -> dict[str, Any]:
        """The options as IPOPT names and values (without casadi's 'ipopt.' prefix)."""
        options: dict[str, Any] = {
            "tol": self.tol,
            "constr_viol_tol": self.constr_viol_tol,
            "acceptable_tol": self.acceptable_tol,
            "max_iter": self.max_iter,
            "limited_memory_max_history": self.limited_memory_max_history,
            "mu_strategy": self.mu_strategy,
            "nlp_scaling_method": self.nlp_scaling_method,
            "linear_solver": self.linear_solver,
            "print_level": self.print_level,
            "hessian_approximation": "limited-memory",   # first derivatives only
            "honor_original_bounds": "yes",              # x inside lbx..ubx, not IPOPT's relaxed box
            "sb": "yes",                                 # no banner
        }
        if self.max_seconds is not None:
            options["max_wall_time"] = float(self.max_seconds)
        options.update(self.extra)
        return options


class _Evaluator:
    """The problem's methods, each called at most once for the last x, with counts and times.

    Also the first exception raised inside a callback, kept for :func:`solve` to re-raise.
    """

    def __init__(self, nlp: SparseNLP, nnz: int) -> None:
        self.nlp = nlp
        self.sizes = {"objective": (), "gradient": (nlp.n,), "constraints": (nlp.m,), "jacobian_values": (nnz,)}
        self.x: np.ndarray | None = None
        self.values: dict[str, Any] = {}
        self.counts = dict.fromkeys(METHODS, 0)
        self.problem_seconds = 0.0
        self.callback_seconds = 0.0
        self.error: BaseException | None = None
        self.interrupt: BaseException | None = None     # raised by the SIGINT handler during the solve

    def __call__(self, method: str, x: np.ndarray) -> Any:
        """The value of nlp.<method>(x), from the cache if x equals the last x."""
        if self.x is None or not np.array_equal(x, self.x):
            self.x = np.array(x, dtype=float)
            self.values = {}
        if method not in self.values:
            start = time.perf_counter()
            value = getattr(self.nlp, method)(self.x.copy())
            self.problem_seconds += time.perf_counter() - start
            self.counts[method] += 1
            if method == "objective":
                value = float(value)
            else:
                value = np.asarray(value, dtype=float)
                if value.shape != self.sizes[method]:
                    raise ValueError(f"{type(self.nlp).__name__}.{method} returned shape {value.shape}, "
                                     f"expected {self.sizes[method]}")
            self.values[method] = value
        return self.values[method]

    def guarded(self, evaluate: Callable[[], None]) -> None:
        """Run evaluate; on any exception keep it (the first one) and make casadi stop IPOPT.

        A Python KeyboardInterrupt is the one exception casadi's IPOPT interface does not
        swallow: it becomes casadi's KeyboardInterruptException, which ends the solve at once.
        Any other exception would make IPOPT shorten the step and call again.
        """
        start = time.perf_counter()
        try:
            if self.error is not None:
                raise KeyboardInterrupt
            if self.interrupt is not None:
                raise self.interrupt
            evaluate()
        except BaseException as error:  # noqa: BLE001 - re-raised by solve()
            if self.error is None:
                self.error = error
            raise KeyboardInterrupt from None
        finally:
            self.callback_seconds += time.perf_counter() - start


class _Function(casadi.Callback):
    """One numpy function of x (and of nominal outputs it ignores) as a casadi Function."""

    def __init__(self, name: str, inputs: list[casadi.Sparsity], output: casadi.Sparsity,
                 evaluate: Callable[[np.ndarray, np.ndarray], None], evaluator: _Evaluator,
                 jacobian: Callable[[dict[str, Any]], _Function] | None = None,
                 jacobian_sparsity: casadi.Sparsity | None = None, opts: dict[str, Any] | None = None) -> None:
        casadi.Callback.__init__(self)
        self.inputs = inputs
        self.output = output
        self.evaluate = evaluate
        self.evaluator = evaluator
        self.make_jacobian = jacobian
        self.jacobian_pattern = jacobian_sparsity
        self.jacobian_function: _Function | None = None  # casadi keeps no Python reference to it
        self.construct(name, opts or {})

    def get_n_in(self) -> int:
        return len(self.inputs)

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> casadi.Sparsity:
        return self.inputs[i]

    def get_sparsity_out(self, i: int) -> casadi.Sparsity:
        return self.output

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple[memoryview, ...], res: tuple[memoryview, ...]) -> int:
        """Write the output's nonzeros into res[0] from x in arg[0] (buffers valid during the call only)."""
        x = np.frombuffer(arg[0], dtype=np.float64)
        out = np.frombuffer(res[0], dtype=np.float64)
        self.evaluator.guarded(lambda: self.evaluate(x, out))
        return 0

    def has_jacobian(self) -> bool:
        return self.make_jacobian is not None

    def get_jacobian(self, name: str, inames: list[str], onames: list[str], opts: dict[str, Any]) -> _Function:
        self.jacobian_function = self.make_jacobian(opts)
        return self.jacobian_function

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return self.jacobian_pattern is not None

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> casadi.Sparsity:
        return self.jacobian_pattern


class Monitor(Protocol):
    """Watches a solve: asked every ``progress_every`` iterations whether to stop it."""

    def stop(self, iteration: int) -> bool:
        """True to end the solve at this iteration (IPOPT's status is then User_Requested_Stop)."""
        ...


class _Progress(casadi.Callback):
    """casadi's iteration callback, called every ``every`` IPOPT iterations: one log line each
    (if ``log``), and the monitor's stop request.

    casadi keeps IPOPT's per-iteration numbers (inf_pr, mu, ...) only for the iterations it
    calls back on, so that reading them (solver.stats()) costs O(iterations / every) per line.
    """

    def __init__(self, n: int, m: int, every: int, evaluator: _Evaluator, log: bool = True,
                 monitor: Monitor | None = None) -> None:
        casadi.Callback.__init__(self)
        self.sizes = {"x": n, "f": 1, "g": m, "lam_x": n, "lam_g": m, "lam_p": 0}
        self.every = every
        self.evaluator = evaluator
        self.logs, self.monitor = log, monitor
        self.stopped = False
        self.solver: casadi.Function | None = None
        self.calls = 0
        self.construct("progress", {})

    def get_n_in(self) -> int:
        return casadi.nlpsol_n_out()

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return casadi.nlpsol_out(i)

    def get_name_out(self, i: int) -> str:
        return "ret"

    def get_sparsity_in(self, i: int) -> casadi.Sparsity:
        return casadi.Sparsity.dense(self.sizes[casadi.nlpsol_out(i)], 1)

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple[memoryview, ...], res: tuple[memoryview, ...]) -> int:
        """Log this iteration; ask IPOPT to stop (1) after an error or at the monitor's request."""
        iteration = self.calls * self.every
        self.calls += 1
        stop = np.frombuffer(res[0], dtype=np.float64)
        stop[0] = 0.0
        try:
            if self.evaluator.error is None and self.logs:
                self.log(iteration, float(np.frombuffer(arg[1], dtype=np.float64)[0]))
            if self.evaluator.error is None and self.monitor is not None and self.monitor.stop(iteration):
                self.stopped = True
                stop[0] = 1.0
        except BaseException as error:  # noqa: BLE001 - re-raised by solve()
            self.evaluator.error = self.evaluator.error or error
        if self.evaluator.error is not None:
            stop[0] = 1.0
        return 0

    def log(self, iteration: int, f: float) -> None:
        """One line from IPOPT's statistics of this iteration (kept by casadi as it goes)."""
        history = self.solver.stats().get("iterations", {}) if self.solver is not None else {}
        last = {key: values[-1] for key, values in history.items() if len(values)}
        logger.info("ipopt iter %5d  f %+.8e  inf_pr %.2e  inf_du %.2e  lg(mu) %5.1f  alpha_pr %.2e",
                    iteration, f, last.get("inf_pr", np.nan), last.get("inf_du", np.nan),
                    np.log10(last["mu"]) if last.get("mu", 0) > 0 else np.nan, last.get("alpha_pr", np.nan))


#: casadi's warnings that say nothing to a user: the interrupt we raise ourselves, and a NaN or inf
#: a problem returns where it has no value (IPOPT then backs off, the contract of such problems).
_SILENCED = ('WARNING("KeyboardInterruptException")', " failed: NaN detected for output ",
             " failed: Inf detected for output ")


class _CasadiWarningFilter:
    """sys.stderr during a solve, less casadi's warnings in :data:`_SILENCED`.

    casadi writes them through Python's sys.stderr; after a problem error the interrupt's line
    would hide the real message, and an evaluation error per backtracking step floods the terminal.
    """

    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.pending = ""

    def write(self, text: str) -> int:
        self.pending += text
        *lines, self.pending = self.pending.split("\n")
        for line in lines:
            if not any(text in line for text in _SILENCED):
                self.stream.write(line + "\n")
        return len(text)

    def flush(self) -> None:
        if self.pending:
            self.stream.write(self.pending)
            self.pending = ""
        self.stream.flush()


def _callbacks(nlp: SparseNLP, evaluator: _Evaluator, rows: np.ndarray, cols: np.ndarray
               ) -> tuple[list[_Function], casadi.Sparsity]:
    """The objective and constraint callbacks (their Jacobians hang off them), and the Jacobian's Sparsity."""
    n, m = nlp.n, nlp.m
    dense_x = casadi.Sparsity.dense(n, 1)
    scalar = casadi.Sparsity.dense(1, 1)
    order = np.lexsort((rows, cols))              # column-major: casadi's nonzero order
    pattern = casadi.Sparsity.triplet(m, n, rows[order].tolist(), cols[order].tolist())

    def objective(x: np.ndarray, out: np.ndarray) -> None:
        out[0] = evaluator("objective", x)

    def gradient(x: np.ndarray, out: np.ndarray) -> None:
        out[:] = evaluator("gradient", x)

    def constraints(x: np.ndarray, out: np.ndarray) -> None:
        out[:] = evaluator("constraints", x)

    def jacobian(x: np.ndarray, out: np.ndarray) -> None:
        out[:] = evaluator("jacobian_values", x)[order]

    row_gradient = casadi.Sparsity.dense(1, n)
    f = _Function("f", [dense_x], scalar, objective, evaluator, jacobian_sparsity=row_gradient,
                  jacobian=lambda opts: _Function("jac_f", [dense_x, scalar], row_gradient, gradient, evaluator,
                                                  opts=opts))
    callbacks = [f]
    if m:
        dense_g = casadi.Sparsity.dense(m, 1)
        callbacks.append(_Function(
            "g", [dense_x], dense_g, constraints, evaluator, jacobian_sparsity=pattern,
            jacobian=lambda opts: _Function("jac_g", [dense_x, dense_g], pattern, jacobian, evaluator, opts=opts)))
    return callbacks, pattern


def _unavailable_option(options: IpoptOptions, detail: str) -> ConfigError:
    """The error for options IPOPT rejects: most often a linear solver that is not installed."""
    if options.linear_solver not in BUNDLED_LINEAR_SOLVERS:
        needs = " (it needs HSL's libhsl on the library path)" if options.linear_solver.startswith("ma") else ""
        return ConfigError(f"IPOPT cannot use linear_solver '{options.linear_solver}'{needs}: {detail}",
                           key="ipopt.linear_solver",
                           hint=f"use one of {', '.join(BUNDLED_LINEAR_SOLVERS)} (bundled with casadi)")
    return ConfigError(f"IPOPT rejected an option ({detail})", key="ipopt",
                       hint="check the option names and values against IPOPT's option list; choices "
                            "that use HSL (equilibration-based scaling) need libhsl, not bundled with casadi")


@contextlib.contextmanager
def _kept_interrupts(evaluator: _Evaluator):
    """In the main thread, wrap the SIGINT handler so that the exception it raises is also kept in
    ``evaluator.interrupt`` (a handler that ignores SIGINT stays as it is; signals reach only the
    main thread, so elsewhere nothing changes)."""
    previous = signal.getsignal(signal.SIGINT)
    if threading.current_thread() is not threading.main_thread() or not callable(previous):
        yield
        return

    def keep(signum: int, frame: Any) -> None:
        try:
            previous(signum, frame)
        except BaseException as error:  # noqa: BLE001 - kept, then raised on
            evaluator.interrupt = evaluator.interrupt or error
            raise

    signal.signal(signal.SIGINT, keep)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def solve(nlp: SparseNLP, options: IpoptOptions | None = None, monitor: Monitor | None = None) -> NLPResult:
    """Solve the problem with IPOPT from nlp.x0.

    Args:
        nlp: The problem (sizes, bounds, functions, Jacobian pattern).
        options: IPOPT settings (defaults: :class:`IpoptOptions`).
        monitor: Asked every ``options.progress_every`` iterations (10 if that is 0) whether to stop.

    Returns:
        The result, whatever IPOPT's status: call :meth:`NLPResult.check` to require feasibility.

    Raises:
        ValueError: The problem's sizes, bounds or Jacobian pattern are inconsistent.
        ConfigError: IPOPT rejected an option (e.g. a linear solver that is not installed).
        KeyboardInterrupt: Ctrl-C during the solve.
        Exception: Whatever the problem raised inside a callback, unchanged.
    """
    options = options or IpoptOptions()
    start = time.perf_counter()
    rows, cols = checked_structure(nlp)
    evaluator = _Evaluator(nlp, rows.size)
    logger.info("ipopt: %d variables, %d constraints, %d Jacobian nonzeros", nlp.n, nlp.m, rows.size)
    callbacks, pattern = _callbacks(nlp, evaluator, rows, cols)
    x = casadi.MX.sym("x", nlp.n)
    problem = {"x": x, "f": callbacks[0](x)}
    if nlp.m:
        problem["g"] = callbacks[1](x)
    every = options.progress_every or 10
    progress = (_Progress(nlp.n, nlp.m, every, evaluator, options.progress_every > 0, monitor)
                if options.progress_every > 0 or monitor is not None else None)
    solver_options: dict[str, Any] = {f"ipopt.{key}": value for key, value in options.ipopt().items()}
    solver_options.update(print_time=False, error_on_fail=False)
    if progress is not None:
        solver_options.update(iteration_callback=progress, iteration_callback_step=every)
    try:
        solver = casadi.nlpsol("ipopt", "ipopt", problem, solver_options)
    except RuntimeError as error:
        raise _unavailable_option(options, str(error).strip().splitlines()[-1]) from None
    if progress is not None:
        progress.solver = solver
    if nlp.m:
        built = solver.get_function("nlp_jac_g").sparsity_out(1)
        if built != pattern:
            raise RuntimeError(f"casadi built a constraint Jacobian with {built.nnz()} nonzeros from a pattern "
                               f"of {pattern.nnz()}: the sparsity was not passed through")
    arguments = {"x0": nlp.x0, "lbx": nlp.lbx, "ubx": nlp.ubx}
    if nlp.m:
        arguments.update(lbg=nlp.lbg, ubg=nlp.ubg)
    with contextlib.redirect_stderr(_CasadiWarningFilter(sys.stderr)) as stderr, _kept_interrupts(evaluator):
        try:
            solution = solver(**arguments)
        finally:
            stderr.flush()
    stats = solver.stats()
    status = str(stats["return_status"])
    if evaluator.error is not None:
        raise evaluator.error
    if evaluator.interrupt is not None:
        raise evaluator.interrupt
    stopped = progress is not None and progress.stopped and status == "User_Requested_Stop"
    if status in ("NonIpopt_Exception_Thrown", "User_Requested_Stop") and not stopped:
        # casadi caught a Ctrl-C outside our callbacks (its own interrupt check): the same request.
        raise KeyboardInterrupt
    if status == "Invalid_Option":
        raise _unavailable_option(options, "status Invalid_Option")
    x_final = np.asarray(solution["x"], dtype=float).ravel()
    f_final = evaluator("objective", x_final)
    g_final = evaluator("constraints", x_final) if nlp.m else np.zeros(0)
    result = NLPResult(
        x=x_final, f=f_final, g=np.array(g_final),
        lam_g=np.asarray(solution["lam_g"], dtype=float).ravel(),
        lam_x=np.asarray(solution["lam_x"], dtype=float).ravel(),
        status=status, success=status in CONVERGED, iterations=int(stats.get("iter_count", 0)),
        evaluations=dict(evaluator.counts), wall_seconds=time.perf_counter() - start,
        callback_seconds=evaluator.callback_seconds, problem_seconds=evaluator.problem_seconds,
        lbx=np.asarray(nlp.lbx, dtype=float), ubx=np.asarray(nlp.ubx, dtype=float),
        lbg=np.asarray(nlp.lbg, dtype=float), ubg=np.asarray(nlp.ubg, dtype=float),
        tolerance=options.constr_viol_tol)
    logger.info("ipopt: %s after %d iterations in %.3f s, f = %.10g, largest violation %.2e",
                status, result.iterations, result.wall_seconds, result.f, result.max_violation)
    return result
