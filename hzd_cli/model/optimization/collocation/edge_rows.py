"""Constraint rows at the ends of the domains: guards, impacts, resets and the PHZD conditions.

* the guard of domain v at its last point (Zhao (17)): the point's height or the contact's
  normal force is zero, a height guard crossed downward (transversality, RC4/RC7, SC2), and,
  with ``strike_speed``, not faster than that (a gentler strike);
* the impact on the edge leaving v (Zhao (18), Ames (4)): M (v+ - v-) = Jc^T Lambda with the
  contacts the impact holds at rest after it, Jc v+ = 0; their normal impulses compressive;
  every contact of v the impact does not hold (the trailing foot) rising after it at
  ``lift_speed`` at least (the impact model's validity: the former stance leg lifts off);
* the reset: the next domain starts at (R q, R v+) (identity without relabelling; v- for a
  smooth edge); the edge closing the cycle carries every coordinate but the base's x:
  periodicity modulo the step's forward translation;
* the partial hybrid zero dynamics conditions at the next domain's entry (Zhao (40),
  Appendix A/B): after the major (relabelling) impact, or into an under-actuated domain, the
  outputs it newly controls start on PZ (y2 = 0: RC2, RC5, SC3; d/dt y2 = 0: RC3, SC4);
  otherwise they start with y2 = 0 (RC5) and, after a minor impact, every output's rate within
  sigma (RC6).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.dynamics.residuals import impact_residual
from hzd_cli.model.optimization.collocation.closed_loop_rows import surface_rows
from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan
from hzd_cli.model.optimization.collocation.layout import VariableLayout
from hzd_cli.model.optimization.collocation.point_rows import (
    PointData,
    add_parameter_derivatives,
)
from hzd_cli.model.optimization.collocation.rows import RowGroup
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.robot.description import CONTACT_TYPES
from hzd_cli.model.robot.motion_kinematics import MotionKinematics


def guard_rows(robot, plan: DomainPlan, end: PointData, settings: TranscriptionSettings) -> list[RowGroup]:
    """h_v = 0 at the domain's last point, and a height guard's point descending there (at most
    at ``strike_speed``, if set)."""
    kind, target = plan.domain.spec.guard
    if kind == "normal_force":
        n = plan.normal_rows[target]
        W = robot.total_mass * 9.81
        g = RowGroup.equal(f"guard of {plan.name}: normal force of {target} zero at its end (Zhao (17))",
                           [end.lam[n] / W])
        return [g.diagonal([0], [end.index["lam"][n]], 1.0 / W)]
    z = end.kin.point(target)[1]
    g = RowGroup.equal(f"guard of {plan.name}: {target} on the ground at its end (Zhao (17))", [z.value])
    g.derivative([0], end.index["q"], z.J[None, :])
    t = RowGroup.at_least(f"guard of {plan.name} crossed downward (RC4/RC7, SC2) [m/s]", [-z.rate],
                          settings.transversality)
    t.derivative([0], end.index["q"], -z.rate_q[None, :])
    t.derivative([0], end.index["v"], -z.J[None, :])
    if settings.strike_speed is None:
        return [g, t]
    s = RowGroup.at_least(f"guard of {plan.name} struck at most at strike_speed (gentle strike) [m/s]", [z.rate],
                          -settings.strike_speed)
    s.derivative([0], end.index["q"], z.rate_q[None, :])
    s.derivative([0], end.index["v"], z.J[None, :])
    return [g, t, s]


def impact_rows(robot, plan: DomainPlan, end: PointData, lay: VariableLayout, z: np.ndarray,
                settings: TranscriptionSettings) -> list[RowGroup]:
    """The plastic impact leaving the domain, the held contacts at rest after it, compressive impulses."""
    i, nv = plan.index, robot.nv
    vp, imp = lay.values(z, f"v_plus[{i}]"), lay.values(z, f"impulse[{i}]")
    vp_idx, imp_idx = lay[f"v_plus[{i}]"].indices, lay[f"impulse[{i}]"].indices
    scale = 1.0 / robot.total_mass
    r = impact_residual(robot, end.q, end.v, vp, imp, plan.held_after)
    g = RowGroup.equal(f"plastic impact after {plan.name} (Zhao (18), Ames (4))", scale * r.r)
    rows = np.arange(nv)
    g.derivative(rows, end.index["q"], scale * r.dr_dq)
    g.derivative(rows, end.index["v"], scale * r.dr_dv_minus)
    g.derivative(rows, vp_idx, scale * r.dr_dv_plus)
    g.derivative(rows, imp_idx, scale * r.dr_dimpulse)
    c = MotionKinematics(robot, end.q, vp, np.zeros(nv)).contact_terms(plan.held_after)
    h = RowGroup.equal(f"contacts held at rest after the impact after {plan.name} (Zhao (18))", c.velocity)
    h.derivative(np.arange(c.velocity.size), end.index["q"], c.velocity_q)
    h.derivative(np.arange(c.velocity.size), vp_idx, c.jacobian)
    return [g, h, _impulse_rows(robot, plan, imp, imp_idx, c.rows, settings)] + _lift_rows(robot, plan, end, vp,
                                                                                           vp_idx, settings)


def _lift_rows(robot, plan: DomainPlan, end: PointData, vp: np.ndarray, vp_idx: np.ndarray,
               settings: TranscriptionSettings) -> list[RowGroup]:
    """The vertical velocity after the impact of each contact point the impact releases, at least
    ``lift_speed`` [m/s]; none where the impact holds every contact of the domain."""
    released = [c for c in plan.domain.contacts if c not in plan.held_after]     # pre-relabel names
    if not released:
        return []
    kin = MotionKinematics(robot, end.q, vp, np.zeros(robot.nv))
    heights = [kin.point(robot.description.contacts[c].point)[1] for c in released]
    g = RowGroup.at_least(f"released contacts lift off after the impact after {plan.name} (impact model) [m/s]",
                          [z.rate for z in heights], settings.lift_speed)
    for r, z in enumerate(heights):
        g.derivative([r], end.index["q"], z.rate_q[None, :])
        g.derivative([r], vp_idx, z.J[None, :])
    return [g]


def _impulse_rows(robot, plan: DomainPlan, imp: np.ndarray, imp_idx: np.ndarray, rows: dict[str, slice],
                  settings: TranscriptionSettings) -> RowGroup:
    """Normal impulses compressive, up to the tolerance times the striking contacts' [N s / kg]."""
    def normal(role: str) -> int:
        return rows[role].start + CONTACT_TYPES[robot.description.contacts[role].type].index("z")
    strike = [normal(c) for c in plan.held_after if c in plan.domain.spec.impact]   # pre-relabel names
    scale = 1.0 / robot.total_mass
    values, group_parts = [], []
    for role in plan.held_after:
        n = normal(role)
        values.append(scale * (imp[n] + settings.impulse_tolerance * sum(imp[s] for s in strike)))
        coef = {n: scale}
        for s in strike:
            coef[s] = coef.get(s, 0.0) + scale * settings.impulse_tolerance
        group_parts.append(coef)
    g = RowGroup.at_least(f"impulses compressive after {plan.name} (Zhao (15))", values)
    for r, coef in enumerate(group_parts):
        g.derivative([r], imp_idx[list(coef)], np.array(list(coef.values()))[None, :])
    return g


def reset_rows(robot, plan: DomainPlan, end: PointData, start: PointData, lay: VariableLayout, z: np.ndarray,
               closing: bool) -> RowGroup:
    """The next domain's first state = the reset of this domain's last one (Zhao (18))."""
    nv, i = robot.nv, plan.index
    R = robot.relabel if plan.relabels else np.eye(nv)
    v_src, v_idx = (lay.values(z, f"v_plus[{i}]"), lay[f"v_plus[{i}]"].indices) if plan.impact else (end.v,
                                                                                                      end.index["v"])
    keep = np.array([k for k in range(nv) if not (closing and robot.coordinates[k] == "base_x")])
    g = RowGroup.equal(f"reset after {plan.name} (Zhao (18)){' and periodicity' if closing else ''}",
                       np.concatenate([(start.q - R @ end.q)[keep], start.v - R @ v_src]))
    rows_q, rows_v = np.arange(keep.size), keep.size + np.arange(nv)
    g.diagonal(rows_q, start.index["q"][keep], 1.0)
    g.derivative(rows_q, end.index["q"], -R[keep])
    g.diagonal(rows_v, start.index["v"], 1.0)
    g.derivative(rows_v, v_idx, -R)
    return g


def entry_rows(plans: list[DomainPlan], j: int, start: PointData, gait: Gait, p0: float, lay: VariableLayout,
               settings: TranscriptionSettings) -> list[RowGroup]:
    """The PHZD conditions at the first point of domain j (module docstring)."""
    plan, before = plans[j], plans[(j - 1) % len(plans)]
    on_surface = before.relabels or plan.domain.actuation == "under"
    groups = []
    if plan.new_outputs:
        y2, dy2 = surface_rows(start.kin, gait, plan.new_outputs, p0)
        groups.append(_surface_group(f"PHZD: new outputs of {plan.name} zero on entry (RC2, RC5, SC3)", y2, start,
                                     lay))
        if on_surface:
            groups.append(_surface_group(f"PHZD: their rates zero on entry into {plan.name} (RC3, SC4)", dy2, start,
                                         lay))
    if before.impact and not on_surface:
        _, dy2 = surface_rows(start.kin, gait, plan.outputs, p0)
        for sign, label in ((1.0, "sigma - rate"), (-1.0, "sigma + rate")):
            g = RowGroup.at_least(f"rates of {plan.name} after the minor impact within sigma (RC6): {label}",
                                  settings.sigma - sign * dy2.values)
            rows = np.arange(dy2.values.size)
            g.derivative(rows, start.index["q"], -sign * dy2.dq)
            g.derivative(rows, start.index["v"], -sign * dy2.dv)
            add_parameter_derivatives(g, rows, dy2, lay, -sign)
            groups.append(g)
    return groups


def _surface_group(name: str, d, start: PointData, lay: VariableLayout) -> RowGroup:
    g = RowGroup.equal(name, d.values)
    rows = np.arange(d.values.size)
    g.derivative(rows, start.index["q"], d.dq)
    g.derivative(rows, start.index["v"], d.dv)
    add_parameter_derivatives(g, rows, d, lay)
    return g
