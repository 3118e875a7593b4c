"""The SLIP return map at vertical leg orientation and its symmetric fixed points: Geyer et al. 2006.

Return map (Geyer 2006): the Poincare section is the vertical leg orientation (VLO) in
single support, x = x_foot. At a given energy E a state on it is u = (z, z') [m, m/s]
(x' > 0 follows from E, :func:`section_state`), so the map P: u -> u' is two-dimensional
(:func:`return_map`). Geyer's one-dimensional apex map y -> y' (apex height at VLO,
z' = 0) is its restriction to z' = 0, with slope dP_z/dz = J[0, 0]; it does not decide
stability by itself, because off the fixed point z' != 0 at the next VLO (e.g. m = 80 kg,
k = 20 kN/m, r0 = 1 m, alpha = 69 deg, E = 820 J: |J[0, 0]| = 0.76 but the eigenvalues of
J have |lambda| = 1.16, and a perturbed walk diverges). Hence the 2-D map.

Fixed points: the dynamics are reversible (x -> 2c - x, t -> -t) in each domain, and the
lift-off (trailing leg reaching r0) is the time reverse of the touch-down, so a walk whose
double support is symmetric about the mid-point c of the two feet (z' = 0 there) and whose
VLO has z' = 0 is periodic: the symmetric gaits of Geyer. They are the roots y* of the
mid-double-support vertical velocity as a function of the VLO height y (z' = 0)
(:func:`symmetry_residual`), found by scanning y and brentq
(:func:`symmetric_apex_heights`); a 1-D root search instead of a 2-D fixed-point search.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from hzd_cli.errors import SimulationError
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.domains import (
    DOUBLE,
    SINGLE,
    Phase,
    double_support,
    single_support,
    touchdown_foot,
)
from hzd_cli.model.slip.model import SlipModel


def section_state(model: SlipModel, u: np.ndarray, energy: float) -> np.ndarray:
    """Full state (4,) at VLO over the foot x = 0 from u = (z, z') and the energy [J].

    Raises:
        SimulationError: no single-support VLO state has that height and energy.
    """
    z, zdot = float(u[0]), float(u[1])
    if not model.touchdown_height < z < model.rest_length:
        raise SimulationError(f"VLO height {z:.6g} m outside (r0 sin alpha_TD, r0) = "
                              f"({model.touchdown_height:.6g}, {model.rest_length:.6g}) m", step=0, time=0.0,
                              domain=SINGLE, reason="section")
    kinetic = energy - model.apex_energy(z, 0.0) - 0.5 * model.mass * zdot ** 2
    if not kinetic > 0.0:
        raise SimulationError(f"energy {energy:.6g} J too low for a VLO at {z:.6g} m", step=0, time=0.0,
                              domain=SINGLE, reason="section")
    return np.array([0.0, z, math.sqrt(2.0 * kinetic / model.mass), zdot])


def step_from_vlo(model: SlipModel, s0: np.ndarray, tol: Tolerances) -> list[Phase]:
    """One step VLO -> touch-down -> lift-off -> next VLO; the stance foot is at x = s0[0].

    Returns:
        The three phases (single, double, single support).
    """
    first = single_support(model, float(s0[0]), s0, 0.0, tol, until="touchdown")
    foot = touchdown_foot(model, first.end)
    double = double_support(model, float(s0[0]), foot, first.end, first.t1, tol)
    last = single_support(model, foot, double.end, double.t1, tol, until="vlo")
    return [first, double, last]


def return_map(model: SlipModel, u: np.ndarray, energy: float, tol: Tolerances) -> np.ndarray:
    """P(u): the VLO state (z, z') [m, m/s] one step after the VLO state u at the given energy."""
    end = step_from_vlo(model, section_state(model, u, energy), tol)[-1].end
    return np.array([end[1], end[3]])


def midpoint_vertical_velocity(double: Phase) -> float:
    """z' [m/s] of a double support when the mass is midway between the feet (zero iff symmetric)."""
    c = 0.5 * (double.feet[0] + double.feet[1])
    if not double.start[0] < c < double.end[0]:
        raise SimulationError("the mass is not midway between the feet during the double support", step=0,
                              time=double.t1, domain=DOUBLE, reason="asymmetric")
    t = brentq(lambda t: double.solution(t)[0] - c, double.t0, double.t1, xtol=1e-15)
    return float(double.solution(t)[3])


def symmetry_residual(model: SlipModel, height: float, energy: float, tol: Tolerances) -> float:
    """Mid-double-support z' [m/s] after a VLO at ``height`` [m] with z' = 0 at ``energy`` [J]."""
    s0 = section_state(model, np.array([height, 0.0]), energy)
    first = single_support(model, 0.0, s0, 0.0, tol, until="touchdown")
    double = double_support(model, 0.0, touchdown_foot(model, first.end), first.end, first.t1, tol)
    return midpoint_vertical_velocity(double)


def apex_height_range(model: SlipModel, energy: float) -> tuple[float, float]:
    """Heights [m] at which a VLO exists at this energy: (r0 sin alpha_TD, min(r0, z_max))."""
    lo, hi = model.touchdown_height, model.rest_length
    if model.apex_energy(hi, 0.0) >= energy:
        if model.apex_energy(lo, 0.0) >= energy:
            return lo, lo
        hi = brentq(lambda z: model.apex_energy(z, 0.0) - energy, lo, hi, xtol=1e-14)
    return lo, hi


def symmetric_apex_heights(model: SlipModel, energy: float, tol: Tolerances, samples: int = 40) -> list[float]:
    """VLO heights y* [m] of the symmetric periodic gaits at this energy (scan of ``samples`` heights, brentq)."""
    lo, hi = apex_height_range(model, energy)
    if hi - lo < 1e-9:
        return []
    margin = 1e-6 * (hi - lo)
    heights = np.linspace(lo + margin, hi - margin, samples)

    def residual(y: float) -> float:
        try:
            return symmetry_residual(model, y, energy, tol)
        except SimulationError:
            return math.nan

    values = [residual(y) for y in heights]
    roots = []
    for a, b, fa, fb in zip(heights[:-1], heights[1:], values[:-1], values[1:]):
        if math.isfinite(fa) and math.isfinite(fb) and fa * fb <= 0.0:
            try:
                roots.append(float(brentq(residual, a, b, xtol=1e-14, rtol=1e-14)))
            except ValueError:        # a failure inside the bracket: no root there
                continue
    return roots
