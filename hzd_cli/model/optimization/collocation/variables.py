"""The decision variables of a transcribed step and their scales and bounds.

Per domain i (its 2 K + 1 points): ``T[i]`` the duration [s]; ``q[i]``, ``v[i]``, ``a[i]``
(P, nv); ``u[i]`` (P, m) [N m]; ``lam[i]`` (P, k) the constraint forces [N, N m] (closures,
then contacts, as :func:`~hzd_cli.model.dynamics.contact_dynamics.contact_constraints`). In an
over-actuated domain, the least-norm input's y[i] (P, nv) (u = B^T y, Jc y = 0). After each impact: ``v_plus[i]`` (nv,) and
``impulse[i]`` (k_held,) [N s]. Shared: ``alpha`` (the gait vector: v_hip, then each output's
walking-function parameters, their rates within ``settings.max_rate``: walking_rates.py) and ``p0``,
the tau offset y_sa(theta+) [m] (Zhao (28)).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.optimization.collocation import hermite_simpson as hs
from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan
from hzd_cli.model.optimization.collocation.initial_guess import Guess
from hzd_cli.model.optimization.collocation.layout import VariableLayout
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.walking_rates import rate_bounds
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.description import CONTACT_TYPES

#: Typical magnitudes: rates [rad/s or m/s], accelerations [rad/s^2], durations [s], p0 [m].
VELOCITY_SCALE, ACCELERATION_SCALE, DURATION_SCALE, OFFSET_SCALE = 1.0, 10.0, 0.2, 0.1
#: Bounds of v_hip [m/s].
SPEED_RANGE = (0.05, 5.0)


def step_layout(robot, plans: list[DomainPlan], template: Gait, alpha0: np.ndarray,
                settings: TranscriptionSettings) -> VariableLayout:
    """The layout of one step's variables (module docstring), scaled to order one."""
    lay, nv = VariableLayout(), robot.nv
    weight = robot.total_mass * 9.81
    n_alpha = template.vector().size
    alpha_lower, alpha_upper = rate_bounds(template, np.inf if settings.max_rate is None else settings.max_rate)
    alpha_lower[0], alpha_upper[0] = SPEED_RANGE
    lay.add("alpha", (n_alpha,), np.maximum(np.abs(alpha0), 0.1), alpha_lower, alpha_upper)
    lay.add("p0", (), OFFSET_SCALE)
    for p, K in zip(plans, settings.intervals_of(len(plans))):
        P, i, m = hs.points(K), p.index, p.domain.B.shape[1]
        limits = p.domain.limits * (np.inf if settings.torque_scale is None else settings.torque_scale)
        lay.add(f"T[{i}]", (), DURATION_SCALE, settings.min_duration, settings.max_duration)
        lay.add(f"q[{i}]", (P, nv), 1.0)
        lay.add(f"v[{i}]", (P, nv), VELOCITY_SCALE)
        lay.add(f"a[{i}]", (P, nv), ACCELERATION_SCALE)
        lay.add(f"u[{i}]", (P, m), np.maximum(np.minimum(p.domain.limits, 1e3) / 4.0, 1e-3), -limits, limits)
        lay.add(f"lam[{i}]", (P, p.constraint_rows), weight / 2.0)
        if p.over_actuated:
            lay.add(f"y[{i}]", (P, nv), 1.0)
        if p.impact:
            lay.add(f"v_plus[{i}]", (nv,), VELOCITY_SCALE)
            lay.add(f"impulse[{i}]", (robot.closure_matrix.shape[0] + _held_rows(robot, p.held_after),),
                    robot.total_mass * 0.5)
    return lay


def _held_rows(robot, contacts: tuple[str, ...]) -> int:
    return sum(len(CONTACT_TYPES[robot.description.contacts[c].type]) for c in contacts)


def guess_vector(lay: VariableLayout, plans: list[DomainPlan], guess: Guess) -> np.ndarray:
    """The physical vector of a guess (multipliers of the least-norm input start at zero)."""
    values: dict[str, np.ndarray] = {"alpha": guess.gait.vector(), "p0": np.array(guess.p0)}
    for p, d in zip(plans, guess.domains):
        i = p.index
        values.update({f"T[{i}]": np.array(d.duration), f"q[{i}]": d.q, f"v[{i}]": d.v, f"a[{i}]": d.a,
                       f"u[{i}]": d.u, f"lam[{i}]": d.lam})
        if f"y[{i}]" in lay:
            values[f"y[{i}]"] = np.zeros(lay[f"y[{i}]"].shape)
        if p.impact:
            values[f"v_plus[{i}]"] = guess.v_plus[i]
            values[f"impulse[{i}]"] = guess.impulses[i]
    return lay.pack(values)


#: Smallest scale of a block scaled by its start's magnitudes (physical units of the block).
SCALE_FLOORS = {"q": 0.1, "v": 0.1, "a": 1.0, "u": 1.0, "lam": 1.0, "y": 1.0}


def scale_by_start(lay: VariableLayout, z0: np.ndarray, kinds: tuple[str, ...] = tuple(SCALE_FLOORS)) -> None:
    """Scale each per-point block column of the given kinds by the largest magnitude the start gives
    it (at least its floor): the solver's variables are then of order one whatever the robot's size."""
    for name, block in lay.blocks.items():
        kind = name.split("[")[0]
        if kind in kinds and len(block.shape) == 2:
            magnitude = np.max(np.abs(lay.values(z0, name)), axis=0)
            lay.rescale(name, np.maximum(magnitude, SCALE_FLOORS[kind])[None, :])
