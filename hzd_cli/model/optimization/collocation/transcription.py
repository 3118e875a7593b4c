"""A gait of a hybrid system as one sparse nonlinear program (direct collocation).

The decision variables (:mod:`~hzd_cli.model.optimization.collocation.variables`) are the
states, accelerations, inputs and constraint forces at the Hermite-Simpson points of every
domain of the cycle, the domains' durations, the impacts' post-impact velocities and impulses,
and the controller's parameters: the gait vector alpha (v_hip and the walking functions of
every output) and the tau offset p0. The constraints
(:mod:`point_rows`, :mod:`admissibility_rows`, :mod:`edge_rows`, :mod:`step_rows`) make the
motion the closed loop's own under the human-inspired controller with gain eps, one step long,
periodic, with partial hybrid zero dynamics and admissible; the cost is the reference's
(Zhao (57) or (59)). All first derivatives are exact.
"""

from __future__ import annotations

from collections.abc import Callable
import numpy as np

from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation import admissibility_rows as adm
from hzd_cli.model.optimization.collocation import edge_rows as edges
from hzd_cli.model.optimization.collocation import hermite_simpson as hs
from hzd_cli.model.optimization.collocation import point_rows as pts
from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan, domain_plans
from hzd_cli.model.optimization.collocation.initial_guess import Guess
from hzd_cli.model.optimization.collocation.rows import Assembly, RowGroup
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.step_rows import step_rows
from hzd_cli.model.optimization.collocation.variables import (
    SCALE_FLOORS,
    guess_vector,
    scale_by_start,
    step_layout,
)
from hzd_cli.model.outputs.gait import Gait

#: A cost of the physical variables: (value, gradient (n,)).
Cost = Callable[["GaitTranscription", np.ndarray], tuple[float, np.ndarray]]


class GaitTranscription:
    """The NLP of one step of a hybrid system's closed loop (module docstring).

    Args:
        system: The domain cycle.
        template: A gait with the outputs and walking functions (its parameters are variables).
        settings: The user constants.
        cost: The reference's cost of the physical variables.
        guess: The starting trajectory (fixes nothing but the start).
    """

    def __init__(self, system: HybridSystem, template: Gait, settings: TranscriptionSettings, cost: Cost,
                 guess: Guess) -> None:
        self.system, self.robot, self.settings, self.cost_fn = system, system.robot, settings, cost
        self.template = system.gait_for(template)
        self.plans: list[DomainPlan] = domain_plans(system, self.template)
        self.fractions = settings.fractions_of(system)
        self.point_fractions = [hs.point_fractions(f) for f in self.fractions]
        self.layout = step_layout(self.robot, self.plans, self.template, guess.gait.vector(), settings)
        self.z0 = guess_vector(self.layout, self.plans, guess)
        self._start_multipliers(guess)
        if settings.scale_by_start:
            scale_by_start(self.layout, self.z0, tuple(SCALE_FLOORS))
        self._cached: tuple[bytes, list[RowGroup]] | None = None
        self._cached_cost: tuple[bytes, tuple[float, np.ndarray]] | None = None
        self.assembly = Assembly(self.groups(self.z0))
        self.row_scale = self._row_scale()

    def _start_multipliers(self, guess: Guess) -> None:
        """The least-norm inputs' y at the guess's inputs (least squares)."""
        for p, d in zip(self.plans, guess.domains):
            if f"y[{p.index}]" in self.layout:
                self.layout.values(self.z0, f"y[{p.index}]")[:] = np.array(
                    [pts.least_norm_multipliers(self.robot, p, q, u) for q, u in zip(d.q, d.u)])

    # -- evaluation -------------------------------------------------------------
    def gait(self, z: np.ndarray) -> Gait:
        """The gait of a physical vector, with its tau offset."""
        return self.template.with_vector(self.layout.values(z, "alpha")).with_tau_offset(float(self.layout.values(z, "p0")))

    def cost(self, z: np.ndarray) -> tuple[float, np.ndarray]:
        """The reference's cost and its gradient (n,) at z."""
        key = z.tobytes()
        if self._cached_cost is None or self._cached_cost[0] != key:
            with np.errstate(all="ignore"):
                self._cached_cost = (key, self.cost_fn(self, z))
        return self._cached_cost[1]

    def groups(self, z: np.ndarray) -> list[RowGroup]:
        """Every constraint row group at z."""
        key = z.tobytes()
        if self._cached is None or self._cached[0] != key:
            with np.errstate(all="ignore"):       # a solver's far trial point is rejected by its values, unwarned
                self._cached = (key, self._groups(z))
        return self._cached[1]

    def _groups(self, z: np.ndarray) -> list[RowGroup]:
        robot, lay, s = self.robot, self.layout, self.settings
        gait, p0 = self.gait(z), float(lay.values(z, "p0"))
        points = [pts.points_of(robot, lay, z, p.index) for p in self.plans]
        groups: list[RowGroup] = []
        for p, domain_points in zip(self.plans, points):
            groups += self._domain_groups(p, domain_points, gait, p0, z)
        for p in self.plans:
            j = (p.index + 1) % len(self.plans)
            end, start = points[p.index][-1], points[j][0]
            groups += edges.guard_rows(robot, p, end, s)
            if p.impact:
                groups += edges.impact_rows(robot, p, end, lay, z, s)
            groups.append(edges.reset_rows(robot, p, end, start, lay, z, closing=j == 0))
            groups += edges.entry_rows(self.plans, j, start, gait, p0, lay, s)
        groups += step_rows(robot, self.plans, points[0][0], points[-1][-1], gait, p0, lay, s)
        return [g for g in groups if g.values.size]

    def _domain_groups(self, p: DomainPlan, domain_points: list, gait: Gait, p0: float,
                       z: np.ndarray) -> list[RowGroup]:
        robot, lay, s, i = self.robot, self.layout, self.settings, p.index
        values = {n: lay.values(z, f"{n}[{i}]") for n in ("q", "v", "a")}
        index = {n: lay[f"{n}[{i}]"].indices for n in ("q", "v", "a")}
        groups = [pts.dynamics_rows(robot, p, domain_points), pts.contact_rows(p, domain_points),
                  pts.closed_loop_rows(p, domain_points, gait, p0, lay, s),
                  hs.defects(f"Hermite-Simpson defects in {p.name}", values, index, float(lay.values(z, f"T[{i}]")),
                             lay[f"T[{i}]"].start, self.fractions[i])]
        if f"y[{i}]" in lay:
            groups.append(pts.least_norm_rows(robot, p, domain_points, lay, z))
        groups += adm.force_rows(robot, self.plans, i, domain_points, s)
        groups.append(adm.clearance_rows(robot, self.plans, i, domain_points, self.point_fractions[i], lay, z, s))
        return groups

    def _row_scale(self) -> np.ndarray:
        """1 / the largest |Jacobian entry| of each row in solver variables at the start (rows of
        order one: IPOPT's own scaling only shrinks rows whose gradients exceed 100)."""
        values = np.abs(self.assembly.jacobian(self.groups(self.z0)) * self.layout.scale[self.assembly.cols])
        largest = np.zeros(self.assembly.m)
        np.maximum.at(largest, self.assembly.rows, values)
        return 1.0 / np.maximum(largest, 1e-8)

    # -- the NLP in solver variables x = z / scale, rows times row_scale -------------
    @property
    def n(self) -> int:
        return self.layout.size

    @property
    def m(self) -> int:
        return self.assembly.m

    @property
    def x0(self) -> np.ndarray:
        return self.z0 / self.layout.scale

    @property
    def lbx(self) -> np.ndarray:
        return self.layout.lower / self.layout.scale

    @property
    def ubx(self) -> np.ndarray:
        return self.layout.upper / self.layout.scale

    @property
    def lbg(self) -> np.ndarray:
        return self.assembly.lower * self.row_scale

    @property
    def ubg(self) -> np.ndarray:
        return self.assembly.upper * self.row_scale

    def physical(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(x, dtype=float) * self.layout.scale

    def objective(self, x: np.ndarray) -> float:
        return self.cost(self.physical(x))[0]

    def gradient(self, x: np.ndarray) -> np.ndarray:
        return self.cost(self.physical(x))[1] * self.layout.scale

    def constraints(self, x: np.ndarray) -> np.ndarray:
        groups = self._valued_groups(x)
        return np.full(self.m, np.nan) if groups is None else self.assembly.values(groups) * self.row_scale

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        return self.assembly.rows, self.assembly.cols

    def jacobian_values(self, x: np.ndarray) -> np.ndarray:
        groups = self._valued_groups(x)
        if groups is None:
            return np.full(self.assembly.rows.size, np.nan)
        values = self.assembly.jacobian(groups)
        return values * self.layout.scale[self.assembly.cols] * self.row_scale[self.assembly.rows]

    def _valued_groups(self, x: np.ndarray) -> list[RowGroup] | None:
        """The row groups at solver point x, or None where they have no value: far trial points of the
        solver can make a segment of zero length or an exponent overflow (ArithmeticError), and the
        solver is told by NaN rows to step back (ipopt_solver's contract)."""
        try:
            return self.groups(self.physical(x))
        except ArithmeticError:
            return None

    # -- reading a solution -----------------------------------------------------
    def named_violations(self, z: np.ndarray) -> dict[str, float]:
        """Largest violation of each constraint family at z (0 where it holds)."""
        g = self.assembly.values(self.groups(z))
        excess = np.maximum(self.assembly.lower - g, 0.0) + np.maximum(g - self.assembly.upper, 0.0)
        return {n: float(np.max(v)) if v.size else 0.0 for n, v in self.assembly.named(excess).items()}

    def x_minus(self, z: np.ndarray) -> np.ndarray:
        """The designed state on the last domain's guard (2 nv,): the step's end before its reset."""
        last = self.plans[-1].index
        return np.concatenate([self.layout.values(z, f"q[{last}]")[-1], self.layout.values(z, f"v[{last}]")[-1]])

