"""Constraint rows of the whole step.

* the stance contact of the first domain at x = 0 when the step starts (the step's frame);
* the tau offset p0 = y_sa(theta+) at that state, so that tau = 0 there (Zhao (28));
* the step length at the major impact, strike point ahead of the stance contact by at least
  MIN_steplength (RC11);
* tau at the end of the step at most the longest step time;
* with ``max_eigenvalue`` (one domain, one point contact, one degree of under-actuation), the
  restricted Poincare map's eigenvalue delta^2 = (L+ / L-)^2 at most that bound, as
  max_eigenvalue L-^2 - L+^2 >= 0 with L- the angular momentum about the stance contact at the
  step's last point and L+ about the new stance contact at its first (after the reset), so that
  the design is as stable as asked when the outputs are held (Ames 2011 Sect. 6).
"""

from __future__ import annotations

from hzd_cli.model.optimization.collocation.domain_plan import DomainPlan
from hzd_cli.model.optimization.collocation.layout import VariableLayout
from hzd_cli.model.optimization.collocation.point_rows import PointData
from hzd_cli.model.optimization.collocation.rows import RowGroup
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.zero_dynamics.restricted_map_sensitivity import contact_momentum


def step_rows(robot, plans: list[DomainPlan], first: PointData, last: PointData, gait: Gait, p0: float,
              lay: VariableLayout, settings: TranscriptionSettings) -> list[RowGroup]:
    """The rows of the module docstring (``first``: the step's first point, ``last``: its last)."""
    desc = robot.description
    stance = desc.contacts[plans[0].domain.contacts[0]].point
    x0 = first.kin.point(stance)[0]
    anchor = RowGroup.equal(f"{stance} at x = 0 when the step starts", [x0.value])
    anchor.derivative([0], first.index["q"], x0.J[None, :])
    s0 = output(gait.velocity_output)(first.kin)
    offset = RowGroup.equal("tau offset p0 = y_sa(theta+) (Zhao (28)) [m]", [s0.value - p0])
    offset.derivative([0], first.index["q"], s0.J[None, :])
    offset.diagonal([0], [lay["p0"].start], -1.0)
    groups = [anchor, offset]
    final = plans[-1]
    kind, strike = final.domain.spec.guard
    if final.relabels and kind == "height":
        toe = desc.contacts[final.domain.contacts[0]].point
        xs, xt = last.kin.point(strike)[0], last.kin.point(toe)[0]
        g = RowGroup.at_least(f"step length: {strike} ahead of {toe} by MIN_steplength (RC11) [m]",
                              [xs.value - xt.value], settings.min_step_length)
        groups.append(g.derivative([0], last.index["q"], (xs.J - xt.J)[None, :]))
    s = output(gait.velocity_output)(last.kin)
    V = gait.v_hip
    tau = (s.value - p0) / V
    g = RowGroup.at_least("tau at the end of the step <= max step time [s]", [settings.max_step_time - tau])
    g.derivative([0], last.index["q"], -s.J[None, :] / V)
    g.diagonal([0], [lay["p0"].start], 1.0 / V)
    g.diagonal([0], [lay["alpha"].start], tau / V)
    groups.append(g)
    if settings.max_eigenvalue is not None:
        groups.append(eigenvalue_row(robot, plans, first, last, settings.max_eigenvalue))
    return groups


def eigenvalue_row(robot, plans: list[DomainPlan], first: PointData, last: PointData, bound: float) -> RowGroup:
    """bound L-^2 - L+^2 >= 0 [kg^2 m^4/s^2] (module docstring), with its derivatives in (q, v) of both points."""
    desc = robot.description
    before = contact_momentum(robot, last.kin, desc.contacts[plans[-1].domain.contacts[0]].point)
    after = contact_momentum(robot, first.kin, desc.contacts[plans[0].domain.contacts[0]].point)
    g = RowGroup.at_least(f"restricted Poincare eigenvalue delta^2 at most {bound:g} (Ames 2011 Sect. 6) "
                          "[kg^2 m^4/s^2]", [bound * before.value ** 2 - after.value ** 2])
    g.derivative([0], last.index["q"], 2.0 * bound * before.value * before.dq[None, :])
    g.derivative([0], last.index["v"], 2.0 * bound * before.value * before.dv[None, :])
    g.derivative([0], first.index["q"], -2.0 * after.value * after.dq[None, :])
    return g.derivative([0], first.index["v"], -2.0 * after.value * after.dv[None, :])
