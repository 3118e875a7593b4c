"""Constraint rows at the collocation points of one domain.

At every point of domain v: the equations of motion (Zhao (12)), the held contacts at the
acceleration level (Zhao (13); their positions and velocities follow from the domain's entry
state through the collocation), the closed loop's controlled rows (Zhao (32)/(34)) and, where
the inputs outnumber the degrees of freedom, the least-norm input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.dynamics.residuals import dynamics_residual
from hzd_cli.model.optimization.collocation.closed_loop_rows import (
    RowDerivatives,
    controlled_rows,
)
from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan
from hzd_cli.model.optimization.collocation.layout import VariableLayout
from hzd_cli.model.optimization.collocation.rows import RowGroup
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.motion_kinematics import MotionKinematics


@dataclass
class PointData:
    """One point's variables, their indices and its kinematics."""

    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    lam: np.ndarray
    index: dict[str, np.ndarray]
    kin: MotionKinematics


def points_of(robot, lay: VariableLayout, z: np.ndarray, i: int) -> list[PointData]:
    """The points of domain i with their kinematics."""
    blocks = {n: lay.values(z, f"{n}[{i}]") for n in ("q", "v", "a", "u", "lam")}
    index = {n: lay[f"{n}[{i}]"].indices for n in ("q", "v", "a", "u", "lam")}
    return [PointData(blocks["q"][k], blocks["v"][k], blocks["a"][k], blocks["u"][k], blocks["lam"][k],
                      {n: index[n][k] for n in index},
                      MotionKinematics(robot, blocks["q"][k], blocks["v"][k], blocks["a"][k]))
            for k in range(blocks["q"].shape[0])]


def dynamics_rows(robot, plan: DomainPlan, pts: list[PointData]) -> RowGroup:
    """Zhao (12) at every point, divided by the robot's weight [1]."""
    nv, scale = robot.nv, 1.0 / (robot.total_mass * 9.81)
    group = RowGroup.equal(f"equations of motion (Zhao (12)) in {plan.name}", np.zeros(len(pts) * nv))
    for k, p in enumerate(pts):
        d = dynamics_residual(robot, p.q, p.v, p.a, p.u, p.lam, plan.domain.contacts, plan.domain.B)
        rows = np.arange(k * nv, (k + 1) * nv)
        group.values[rows] = scale * d.r
        for name, block in (("q", d.dr_dq), ("v", d.dr_dv), ("a", d.dr_da), ("u", d.dr_du), ("lam", d.dr_dlam)):
            group.derivative(rows, p.index[name], scale * block)
    return group


def contact_rows(plan: DomainPlan, pts: list[PointData]) -> RowGroup:
    """Zhao (13): closures and held contacts at rest in acceleration, J a + Jdot v = 0 [m/s^2]."""
    k_c = plan.constraint_rows
    group = RowGroup.equal(f"held contacts (Zhao (13)) in {plan.name}", np.zeros(len(pts) * k_c))
    for k, p in enumerate(pts):
        c = p.kin.contact_terms(plan.domain.contacts)
        rows = np.arange(k * k_c, (k + 1) * k_c)
        group.values[rows] = c.acceleration
        group.derivative(rows, p.index["q"], c.acceleration_q)
        group.derivative(rows, p.index["v"], c.acceleration_v)
        group.derivative(rows, p.index["a"], c.jacobian)
    return group


def add_parameter_derivatives(group: RowGroup, rows: np.ndarray, d: RowDerivatives, lay: VariableLayout,
                              scale: float = 1.0) -> None:
    """The derivatives of rows in the gait vector and the tau offset."""
    group.derivative(rows, lay["alpha"].indices, scale * d.dalpha)
    group.derivative(rows, [lay["p0"].start], scale * d.dp0[:, None])


def closed_loop_rows(plan: DomainPlan, pts: list[PointData], gait: Gait, p0: float, lay: VariableLayout,
                     settings: TranscriptionSettings) -> RowGroup:
    """Zhao (32)/(34): the controlled rows at every point, divided by eps^2 [rad]."""
    r, scale = plan.rows, 1.0 / max(settings.epsilon ** 2, 1.0)
    group = RowGroup.equal(f"closed-loop outputs (Zhao (32)/(34)) in {plan.name}", np.zeros(len(pts) * r))
    derivatives = controlled_rows([p.kin for p in pts], gait, plan.outputs, p0, settings.epsilon, settings.k1,
                                  plan.uses_y1)
    for k, (p, d) in enumerate(zip(pts, derivatives)):
        rows = np.arange(k * r, (k + 1) * r)
        group.values[rows] = scale * d.values
        for name, block in (("q", d.dq), ("v", d.dv), ("a", d.da)):
            group.derivative(rows, p.index[name], scale * block)
        add_parameter_derivatives(group, rows, d, lay, scale)
    return group


def least_norm_rows(robot, plan: DomainPlan, pts: list[PointData], lay: VariableLayout, z: np.ndarray) -> RowGroup:
    """The least-norm input of an over-actuated domain (Zhao (32) with a pseudo-inverse).

    With as many controlled rows as degrees of freedom, an input changes the motion only through
    B u modulo range(Jc^T): the inputs that leave every row's acceleration unchanged are those with
    B n = Jc^T nu (they only load the contacts). The least-norm input is orthogonal to them, which
    holds exactly when u = B^T y for some y with Jc y = 0 (then u . n = y^T Jc^T nu = 0). Rows:
    u - B^T y = 0 (m), Jc y = 0 (k), with y (nv,) a variable per point.
    """
    i, nv, k_c, m = plan.index, robot.nv, plan.constraint_rows, plan.domain.B.shape[1]
    ys, y_idx = lay.values(z, f"y[{i}]"), lay[f"y[{i}]"].indices
    size = m + k_c
    group = RowGroup.equal(f"least-norm inputs (Zhao (32)) in {plan.name}", np.zeros(len(pts) * size))
    for k, p in enumerate(pts):
        c = MotionKinematics(robot, p.q, ys[k], np.zeros(nv)).contact_terms(plan.domain.contacts)
        first, second = np.arange(k * size, k * size + m), np.arange(k * size + m, (k + 1) * size)
        group.values[first] = p.u - plan.domain.B.T @ ys[k]
        group.diagonal(first, p.index["u"], 1.0)
        group.derivative(first, y_idx[k], -plan.domain.B.T)
        group.values[second] = c.velocity
        group.derivative(second, p.index["q"], c.velocity_q)
        group.derivative(second, y_idx[k], c.jacobian)
    return group


def least_norm_multipliers(robot, plan: DomainPlan, q: np.ndarray, u: np.ndarray) -> np.ndarray:
    """y of :func:`least_norm_rows` for a given input, in least squares (exact where u is the
    least-norm input): a start for the multipliers."""
    c = MotionKinematics(robot, q, np.zeros(robot.nv), np.zeros(robot.nv)).contact_terms(plan.domain.contacts)
    A = np.vstack([plan.domain.B.T, c.jacobian])
    return np.linalg.lstsq(A, np.concatenate([u, np.zeros(c.jacobian.shape[0])]), rcond=None)[0]
