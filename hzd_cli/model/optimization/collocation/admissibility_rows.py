"""Admissibility at the collocation points of a domain, Zhao (15), (RC9-10), SC5-SC8.

* normal forces of the held contacts at least a margin (compressive: the ground pushes);
* friction cones of each foot, |F_x| <= mu (sum of the foot's normal forces), mu less the
  settings' friction margin: a foot held at its heel (x, z) and toe (z) has one cone; where a
  foot lifts off at the domain's end (its normal force is the guard and the next domain does
  not hold it), its tangential force vanishes there too, the cone's limit;
* every contact point that the domain does not hold above the ground, the swing foot's points
  above the clearance bump h_max (4 s (1 - s))^2 (RC9-10's h_quad made flat at its ends), s the
  fraction of the point's swing
  (from the start of the domain that releases it to the end of the step); the guard's point
  reaches the ground only at the domain's end, and a point the domain before held starts on it
  (the row there would repeat what the contact, the guard and the reset already impose).
Forces are divided by the robot's weight.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.dynamics.hybrid_system import swap_role
from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan
from hzd_cli.model.optimization.collocation.layout import VariableLayout
from hzd_cli.model.optimization.collocation.point_rows import PointData
from hzd_cli.model.optimization.collocation.rows import RowGroup
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings


def force_rows(robot, plans: list[DomainPlan], i: int, pts: list[PointData],
               settings: TranscriptionSettings) -> list[RowGroup]:
    """Normal forces, friction cones of each foot and the tangential force of a foot that lifts off."""
    plan, W = plans[i], robot.total_mass * 9.81
    kind, target = plan.domain.spec.guard
    last = len(pts) - 1
    normals = [(role, plan.normal_rows[role]) for role in plan.domain.contacts]
    next_feet = {robot.description.foot_of(c) for c in plans[(i + 1) % len(plans)].domain.contacts}
    lifting = kind == "normal_force" and robot.description.foot_of(target) not in next_feet
    forces = RowGroup.at_least(f"normal forces compressive (Zhao (15)) in {plan.name}", np.zeros(0))
    cones = RowGroup.at_least(f"friction cones |F_x| <= mu F_z of each foot (Zhao (15)) in {plan.name}", np.zeros(0))
    liftoff = RowGroup.equal(f"tangential force at lift-off (Zhao (15), SC7) in {plan.name}", np.zeros(0))
    f_values, c_values, l_values = [], [], []
    for k, p in enumerate(pts):
        for role, n in normals:
            if not (kind == "normal_force" and role == target and k == last):
                forces.diagonal([len(f_values)], [p.index["lam"][n]], 1.0 / W)
                f_values.append(p.lam[n] / W)
        for role, t in (plan.tangential_rows.items() if settings.friction else ()):
            if lifting and role == target and k == last:
                liftoff.diagonal([len(l_values)], [p.index["lam"][t]], 1.0 / W)
                l_values.append(p.lam[t] / W)
                continue
            mu = robot.description.contacts[role].friction * (1.0 - settings.friction_margin)
            same = [n for other, n in normals if robot.description.foot_of(other) == robot.description.foot_of(role)]
            for sign in (1.0, -1.0):
                cols = [p.index["lam"][n] for n in same] + [p.index["lam"][t]]
                cones.derivative([len(c_values)], cols, np.array([mu / W] * len(same) + [sign / W])[None, :])
                c_values.append((mu * sum(p.lam[n] for n in same) + sign * p.lam[t]) / W)
    for group, values in ((forces, f_values), (cones, c_values), (liftoff, l_values)):
        group.values = np.array(values)
        group.lower = np.full(len(values), settings.force_margin if group is forces else 0.0)
        group.upper = np.zeros(len(values)) if group is liftoff else np.full(len(values), np.inf)
    return [forces, cones, liftoff]


def clearance_rows(robot, plans: list[DomainPlan], i: int, pts: list[PointData], fractions: np.ndarray,
                   lay: VariableLayout, z: np.ndarray, settings: TranscriptionSettings) -> RowGroup:
    """Heights of the points domain i does not hold above 0, or above h_quad for swing points [m]
    (``fractions``: the points' fractions of the domain)."""
    plan = plans[i]
    kind, target = plan.domain.spec.guard
    held = {robot.description.contacts[c].point for c in plan.domain.contacts}
    held_before = {robot.description.contacts[c].point for c in plans[(i - 1) % len(plans)].domain.contacts}
    if plans[(i - 1) % len(plans)].relabels:
        held_before = {robot.description.contacts[swap_role(c)].point
                       for c in plans[(i - 1) % len(plans)].domain.contacts}
    free = dict.fromkeys(robot.description.contacts[c].point for c in robot.description.contacts)
    free = [pt for pt in free if pt not in held]
    T = np.array([float(lay.values(z, f"T[{j}]")) for j in range(len(plans))])
    T_idx = [lay[f"T[{j}]"].start for j in range(len(plans))]
    group = RowGroup.at_least(f"contact points above the ground, swing foot above h_quad (RC9-10) in "
                              f"{plan.name}", np.zeros(0))
    values, last = [], len(pts) - 1
    for pt in free:
        lift = _lift_domain(robot, plans, pt) if pt in plan.swing_points else None
        for k, p in enumerate(pts):
            if (kind == "height" and pt == target and k == last) or (k == 0 and pt in held_before):
                continue                          # on the ground there by the guard or the contact before
            height = p.kin.point(pt)[1]
            row = len(values)
            quad, dquad = (0.0, np.zeros(len(plans))) if lift is None else _quadratic(T, i, fractions[k], lift,
                                                                                      settings.h_max)
            values.append(height.value - quad)
            group.derivative([row], p.index["q"], height.J[None, :])
            group.derivative([row], T_idx, -dquad[None, :])
    group.values = np.array(values)
    group.lower, group.upper = np.zeros(len(values)), np.full(len(values), np.inf)
    return group


def _lift_domain(robot, plans: list[DomainPlan], point: str) -> int:
    """The domain that starts the point's swing: after the last one that holds it."""
    holding = [p.index for p in plans if point in {robot.description.contacts[c].point for c in p.domain.contacts}]
    return (max(holding) + 1) if holding else 0


def _quadratic(T: np.ndarray, i: int, fraction: float, lift: int, h_max: float) -> tuple[float, np.ndarray]:
    """The clearance bump h(s) = h_max (4 s (1 - s))^2 at a point (``fraction`` of domain i) and its
    derivative in the durations: peak h_max mid-swing like Zhao's quadratic h_quad (RC9-10), but
    flat at both ends, because a point that lifts off from rest rises like t^2 and could not stay
    above a bound that grows linearly from zero."""
    N = T.size
    dt = np.array([1.0 if j < i else (fraction if j == i else 0.0) for j in range(N)])
    dl = np.array([1.0 if j < lift else 0.0 for j in range(N)])
    t, t_lift, total = float(dt @ T), float(dl @ T), float(T.sum())
    span = total - t_lift
    s = (t - t_lift) / span
    ds = (dt - dl) / span - (t - t_lift) * (np.ones(N) - dl) / span**2
    b = 4.0 * s * (1.0 - s)
    return h_max * b * b, h_max * 2.0 * b * 4.0 * (1.0 - 2.0 * s) * ds
