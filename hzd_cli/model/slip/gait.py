"""Periodic SLIP walking gaits and their stability: the 2 x 2 Jacobian of the VLO return map.

A gait (:class:`SlipGait`) is a fixed point u* = P(u*) of the return map of
:mod:`~hzd_cli.model.slip.return_map` at an energy E; it is stable iff both eigenvalues of
J = DP(u*) lie inside the unit circle (Geyer's 1-D slope J[0, 0] alone does not decide
it). :func:`analyse_gait` starts from a symmetric gait's VLO height and polishes u* by
Newton's chord method on the full 2-D map, giving the residual |P(u*) - u*|;
:func:`gaits_at_energy` and :func:`gaits_at_speed` find every symmetric gait at an energy
or a mean speed.

Jacobian by central differences with step h: the truncation error of the eigenvalues is
~6e-6 (h / 1e-4)^2 (measured at the stable gaits of the tests: they change by 6e-6 from
h = 1e-4 to 1e-6 and by 7e-8 from 1e-5 to 1e-6), while the integration noise of the map
(rtol = 1e-11, atol = 1e-12) is ~2e-15, i.e. ~2e-15 / h in the quotient; h = 1e-6 [m, m/s]
keeps both near 1e-9. A perturbed multi-step walk
(:mod:`~hzd_cli.model.slip.perturbation`) checks the result.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import root

from hzd_cli.errors import InfeasibleError, SimulationError
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.domains import SINGLE, Phase
from hzd_cli.model.slip.model import SlipModel
from hzd_cli.model.slip.return_map import (
    midpoint_vertical_velocity,
    return_map,
    section_state,
    step_from_vlo,
    symmetric_apex_heights,
)
from hzd_cli.model.stability.poincare import (
    central_difference_jacobian,
    newton_fixed_point,
)

#: Central-difference step of the return-map Jacobian [m, m/s] (module docstring).
DEFAULT_STEP = 1e-6


@dataclass
class SlipGait:
    """A periodic SLIP walking gait and its stability.

    Attributes:
        model: The model (with its touch-down angle).
        energy: E [J].
        fixed_point: u* = (z, z') at VLO [m, m/s].
        apex_speed: x' at VLO [m/s].
        residual: |P(u*) - u*|_inf [m, m/s].
        jacobian: J = DP(u*) (2, 2).
        eigenvalues: Of J (complex), by decreasing magnitude.
        step_length: Distance between successive footholds [m].
        step_time: Duration of one step [s].
        double_support_time: Duration of the double support [s].
        fd_step: Central-difference step used for J [m, m/s].
    """

    model: SlipModel
    energy: float
    fixed_point: np.ndarray
    apex_speed: float
    residual: float
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    step_length: float
    step_time: float
    double_support_time: float
    fd_step: float
    phases: list[Phase] = field(default_factory=list, repr=False)

    @property
    def spectral_radius(self) -> float:
        """max |lambda| of J."""
        return float(np.max(np.abs(self.eigenvalues)))

    @property
    def stable(self) -> bool:
        """Both eigenvalues inside the unit circle."""
        return self.spectral_radius < 1.0

    @property
    def speed(self) -> float:
        """Mean forward speed, step length / step time [m/s]."""
        return self.step_length / self.step_time

    @property
    def geyer_slope(self) -> float:
        """dy'/dy of Geyer's 1-D apex map (the map restricted to z' = 0), J[0, 0]."""
        return float(self.jacobian[0, 0])


def analyse_gait(model: SlipModel, height: float, energy: float, tol: Tolerances,
                 fd_step: float = DEFAULT_STEP) -> SlipGait:
    """Jacobian, Newton polish and step data of the periodic gait through VLO (height, 0)."""
    P = lambda u: return_map(model, u, energy, tol)  # noqa: E731
    u0 = np.array([height, 0.0])
    jac = central_difference_jacobian(P, u0, fd_step)
    u, _, residual = newton_fixed_point(P, u0, jac, tol=1e-12, iterations=4)
    if not residual < 1e-8:
        raise InfeasibleError(f"Newton's method did not converge to a fixed point of the SLIP return map "
                              f"(residual {residual:.2e})", domain=SINGLE)
    if np.max(np.abs(u - u0)) > 1e-7:
        jac = central_difference_jacobian(P, u, fd_step)
    s_star = section_state(model, u, energy)
    phases = step_from_vlo(model, s_star, tol)
    eig = np.linalg.eigvals(jac)
    eig = eig[np.argsort(-np.abs(eig))]
    double = phases[1]
    return SlipGait(model, energy, u, float(s_star[2]), residual, jac, eig, double.feet[1] - double.feet[0],
                    phases[-1].t1, double.t1 - double.t0, fd_step, phases)


def gaits_at_energy(model: SlipModel, energy: float, tol: Tolerances, samples: int = 40,
                    fd_step: float = DEFAULT_STEP) -> list[SlipGait]:
    """All symmetric periodic gaits found at this energy, most stable first."""
    heights = symmetric_apex_heights(model, energy, tol, samples)
    return _analysed(model, [(y, energy) for y in heights], tol, fd_step)


def gaits_at_speed(model: SlipModel, speed: float, tol: Tolerances, samples: int = 24,
                   fd_step: float = DEFAULT_STEP) -> list[SlipGait]:
    """Symmetric periodic gaits of mean forward speed ``speed`` [m/s], most stable first.

    Seeds: the symmetric gaits at the energies of VLO states (y, x' = speed) for six heights y
    between r0 sin alpha_TD and r0; from the three whose speed is nearest, Newton's method
    (``scipy.optimize.root``) solves symmetry and speed for (y, E).
    """
    found: list[tuple[float, float]] = []
    for _, h, energy in sorted(_speed_seeds(model, speed, tol, samples))[:3]:
        p = _solve_speed(model, speed, tol, h, energy)
        if p is not None and not any(abs(p[0] - q[0]) < 1e-7 for q in found):
            found.append(p)
    return _analysed(model, found, tol, fd_step)


def _analysed(model: SlipModel, points: Iterable[tuple[float, float]], tol: Tolerances,
              fd_step: float) -> list[SlipGait]:
    """The gaits through VLO (y, 0) at energy E of the points (y, E), most stable first (failures left out)."""
    gaits = []
    for height, energy in points:
        try:
            gaits.append(analyse_gait(model, height, energy, tol, fd_step))
        except (SimulationError, InfeasibleError):
            continue
    return sorted(gaits, key=lambda g: g.spectral_radius)


def _speed_seeds(model: SlipModel, speed: float, tol: Tolerances, samples: int) -> list[tuple[float, float, float]]:
    """(|mean speed - speed|, y, E) of the symmetric gaits at the energies of VLO states (y, x' = speed)."""
    seeds = []
    for y in np.linspace(model.touchdown_height, model.rest_length, 8)[1:-1]:
        energy = model.apex_energy(float(y), speed)
        for h in symmetric_apex_heights(model, energy, tol, samples):
            try:
                seeds.append((abs(_speed_residual(model, np.array([h, energy]), speed, tol)[1]), h, energy))
            except SimulationError:
                continue
    return seeds


def _solve_speed(model: SlipModel, speed: float, tol: Tolerances, height: float,
                 energy: float) -> tuple[float, float] | None:
    """(y, E) of the symmetric gait of mean speed ``speed`` from the seed (height, energy); None if not found."""
    scale = np.array([1.0, model.mass * speed])      # E in units of m v [J per m/s]

    def fun(p: np.ndarray) -> np.ndarray:
        try:
            return _speed_residual(model, p * scale, speed, tol)
        except SimulationError:
            return np.array([1e3, 1e3])

    sol = root(fun, np.array([height, energy]) / scale, method="hybr", options={"xtol": 1e-13})
    p = sol.x * scale
    return (float(p[0]), float(p[1])) if np.max(np.abs(fun(sol.x))) < 1e-9 else None


def _speed_residual(model: SlipModel, p: np.ndarray, speed: float, tol: Tolerances) -> np.ndarray:
    """(mid-double-support z', mean speed - target) [m/s] of the step from VLO (p[0], 0) at energy p[1]."""
    phases = step_from_vlo(model, section_state(model, np.array([p[0], 0.0]), p[1]), tol)
    return np.array([midpoint_vertical_velocity(phases[1]),
                     (phases[1].feet[1] - phases[1].feet[0]) / phases[-1].t1 - speed])
