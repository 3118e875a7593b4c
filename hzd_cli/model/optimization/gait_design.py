"""A designed gait: what every gait problem returns, and how a transcription is solved.

The one result type of ``hzd optimize``: the gait (walking-function parameters and tau
offset), its state on the last domain's guard, the cost, the largest violation of every
constraint family, the transcribed step and the solver's account.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.constraint_projection import project
from hzd_cli.model.optimization.ipopt_solver import CONVERGED, IpoptOptions, solve
from hzd_cli.model.optimization.near_feasible import (
    FIND_ITERATIONS,
    NEAR,
    STALL_ITERATIONS,
    CheapestNearFeasible,
)
from hzd_cli.model.outputs.gait import Gait

#: Largest constraint violation of an accepted design (the rows are of order one).
DESIGN_TOLERANCE = 1e-6


@dataclass
class DomainStep:
    """The transcribed motion in one domain: duration [s], point times (P,) [s] from the step's
    start, states (P, 2 nv) and inputs (P, m) [N m]."""

    name: str
    duration: float
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray


@dataclass
class GaitDesign:
    """The result of a gait problem.

    Attributes:
        gait: The gait with its tau offset.
        x_minus: The designed state on the last domain's guard (2 nv,), the gait's initial state.
        cost: The reference's cost at the gait; cost_label: its name and equation.
        violations: Constraint family -> its largest violation (0 where it holds).
        steps: The transcribed step, domain by domain.
        status, iterations, seconds: The solver's status, iterations and wall time [s].
        size: Variables, constraints and Jacobian nonzeros of the NLP.
        solution: The transcription's physical vector at the design (n,).
    """

    gait: Gait
    x_minus: np.ndarray
    cost: float
    cost_label: str
    violations: dict[str, float]
    steps: list[DomainStep]
    status: str
    iterations: int
    seconds: float
    size: tuple[int, int, int]
    solution: np.ndarray

    @property
    def max_violation(self) -> float:
        return max(self.violations.values(), default=0.0)

    @property
    def feasible(self) -> bool:
        return self.max_violation <= DESIGN_TOLERANCE

    @property
    def converged(self) -> bool:
        """Whether IPOPT met its optimality test (not a stopped or cut-off solve's projected point)."""
        return self.status.split(";")[0] in CONVERGED

    def worst(self, count: int = 3) -> list[tuple[str, float]]:
        """The most violated constraint families, largest first."""
        return sorted(((k, v) for k, v in self.violations.items() if v > DESIGN_TOLERANCE), key=lambda kv: -kv[1])[:count]


def design(transcription: GaitTranscription, options: IpoptOptions, cost_label: str,
           stall_iterations: int = STALL_ITERATIONS) -> GaitDesign:
    """Solve the transcription with IPOPT from its start and read the gait off the solution.

    Where IPOPT does not converge (its iteration limit, or the stop of :mod:`near_feasible` once
    its cheapest near-feasible point has stalled for ``stall_iterations``), that point, projected onto
    the rows, is the design if the projection meets them all; the status says so.
    """
    start = time.perf_counter()
    watched = CheapestNearFeasible(transcription, stall_iterations)
    result = solve(watched, options, monitor=watched)
    status = result.status
    if result.status == "User_Requested_Stop":
        status = (f"stopped: no point within {NEAR:g} of every row in {FIND_ITERATIONS} iterations"
                  if watched.best is None
                  else f"stopped: no cheaper near-feasible point in {stall_iterations} iterations")
    solved = read_design(transcription, transcription.physical(result.x), cost_label, status, result.iterations)
    if (result.success and solved.feasible) or watched.best is None:
        solved.seconds = time.perf_counter() - start
        return solved
    projection = project(transcription, watched.best)
    projected = read_design(transcription, transcription.physical(projection.x), cost_label,
                            f"{status}; its cheapest near-feasible point (cost {watched.best_cost:.4g}, violation "
                            f"{watched.best_violation:.1e}) projected onto the rows in {projection.steps} Newton steps",
                            result.iterations)
    out = projected if projected.feasible else solved
    out.seconds = time.perf_counter() - start
    return out


def read_design(tr: GaitTranscription, z: np.ndarray, cost_label: str, status: str = "start", iterations: int = 0,
                seconds: float = 0.0) -> GaitDesign:
    """The design at a physical vector z of the transcription."""
    steps, t0 = [], 0.0
    for plan, fractions in zip(tr.plans, tr.point_fractions):
        i = plan.index
        T = float(tr.layout.values(z, f"T[{i}]"))
        x = np.hstack([tr.layout.values(z, f"q[{i}]"), tr.layout.values(z, f"v[{i}]")])
        steps.append(DomainStep(plan.name, T, t0 + T * fractions, x.copy(), tr.layout.values(z, f"u[{i}]").copy()))
        t0 += T
    return GaitDesign(tr.gait(z), tr.x_minus(z), tr.cost(z)[0], cost_label, tr.named_violations(z), steps, status,
                      iterations, seconds, (tr.n, tr.m, int(tr.assembly.rows.size)), np.array(z, dtype=float))
