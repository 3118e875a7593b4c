"""Constraint rows at the collocation points of one domain.

At every point of domain v: the equations of motion (Zhao (12)), the held contacts at the
acceleration level (Zhao (13); their positions and velocities follow from the domain's entry
state through the collocation), the closed loop's controlled rows (Zhao (32)/(34)), the
least-norm input where the rows are fewer than the inputs, and admissibility (Zhao (15)):
compressive normal forces, friction cones, and the swing points above the clearance
quadratic (RC9-10).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.dynamics.residuals import dynamics_residual, impact_residual
from hzd_cli.model.optimization.collocation.closed_loop_rows import (
    RowDerivatives,
    controlled_rows,
    row_jacobians,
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
    for k, p in enumerate(pts):
        d = controlled_rows(p.kin, gait, plan.outputs, p0, settings.epsilon, settings.k1, plan.uses_y1)
        rows = np.arange(k * r, (k + 1) * r)
        group.values[rows] = scale * d.values
        for name, block in (("q", d.dq), ("v", d.dv), ("a", d.da)):
            group.derivative(rows, p.index[name], scale * block)
        add_parameter_derivatives(group, rows, d, lay, scale)
    return group


def least_norm_rows(robot, plan: DomainPlan, pts: list[PointData], gait: Gait, p0: float, lay: VariableLayout,
                    z: np.ndarray) -> RowGroup:
    """The least-norm input (Zhao (32) with a pseudo-inverse): u = argmin |u|^2 over the inputs that
    realize the controlled rows, as its stationarity conditions with multipliers z, mu, w:
    M z + Jc^T mu - J_r^T w = 0, Jc z = 0, u - B^T z = 0, with J_r the rows' Jacobians in a."""
    i, nv, k_c, m = plan.index, robot.nv, plan.constraint_rows, plan.domain.B.shape[1]
    zs, mus, ws = (lay.values(z, f"{n}[{i}]") for n in ("z", "mu", "w"))
    idx = {n: lay[f"{n}[{i}]"].indices for n in ("z", "mu", "w")}
    size = nv + k_c + m
    group = RowGroup.equal(f"least-norm inputs (Zhao (32)) in {plan.name}", np.zeros(len(pts) * size))
    for k, p in enumerate(pts):
        imp = impact_residual(robot, p.q, np.zeros(nv), zs[k], -mus[k], plan.domain.contacts)
        R = row_jacobians(robot, p.q, gait, plan.outputs, p0, plan.uses_y1, ws[k])
        c = MotionKinematics(robot, p.q, zs[k], np.zeros(nv)).contact_terms(plan.domain.contacts)
        first, second, third = (np.arange(k * size, k * size + nv), np.arange(k * size + nv, k * size + nv + k_c),
                                np.arange(k * size + nv + k_c, (k + 1) * size))
        group.values[first] = imp.r - R.J.T @ ws[k]
        group.derivative(first, p.index["q"], imp.dr_dq - R.dq)
        group.derivative(first, idx["z"][k], imp.dr_dv_plus)
        group.derivative(first, idx["mu"][k], -imp.dr_dimpulse)
        group.derivative(first, idx["w"][k], -R.J.T)
        group.derivative(first, lay["alpha"].indices, -R.dalpha)
        group.derivative(first, [lay["p0"].start], -R.dp0[:, None])
        group.values[second] = c.velocity
        group.derivative(second, p.index["q"], c.velocity_q)
        group.derivative(second, idx["z"][k], c.jacobian)
        group.values[third] = p.u - plan.domain.B.T @ zs[k]
        group.diagonal(third, p.index["u"], 1.0)
        group.derivative(third, idx["z"][k], -plan.domain.B.T)
    return group


def least_norm_multipliers(robot, plan: DomainPlan, q: np.ndarray, u: np.ndarray, gait: Gait,
                           p0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """z, mu, w of :func:`least_norm_rows` for a given input, in least squares (exact where u is
    the least-norm input): a start for the multipliers."""
    nv, k_c, r = robot.nv, plan.constraint_rows, plan.rows
    M = pin.crba(robot.model, robot.dynamics_data, q)
    M = np.triu(M) + np.triu(M, 1).T
    c = MotionKinematics(robot, q, np.zeros(nv), np.zeros(nv)).contact_terms(plan.domain.contacts)
    J_r = row_jacobians(robot, q, gait, plan.outputs, p0, plan.uses_y1, np.zeros(r)).J
    m = plan.domain.B.shape[1]
    A = np.block([[plan.domain.B.T, np.zeros((m, k_c)), np.zeros((m, r))],
                  [M, c.jacobian.T, -J_r.T],
                  [c.jacobian, np.zeros((k_c, k_c)), np.zeros((k_c, r))]])
    sol = np.linalg.lstsq(A, np.concatenate([u, np.zeros(nv + k_c)]), rcond=None)[0]
    return sol[:nv], sol[nv:nv + k_c], sol[nv + k_c:]
