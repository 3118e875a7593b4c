"""A perturbed SLIP walk checked against the linearized return map: the stability verdict, simulated.

From u* + d_0, d_0 of size 1e-5 along the dominant eigenvector of J = DP(u*), the walk is
stepped with the nonlinear return map and compared, step by step, with the linear
prediction J^n d_0 (:class:`PerturbationCheck`): its growth per step equals max |lambda|
when J describes the walk. An independent check of the difference Jacobian of
:mod:`~hzd_cli.model.slip.gait`, since a wrong J would still give eigenvalues.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.errors import SimulationError
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.gait import SlipGait
from hzd_cli.model.slip.return_map import return_map


@dataclass
class PerturbationCheck:
    """A walk from u* + d_0, d_0 along the dominant eigenvector (real part), compared with J.

    Attributes:
        deviations: |u_n - u*| after n = 0..N steps [m, m/s].
        predicted: |J^n d_0|, the linearization's prediction.
        growth: (|c_N| / |c_0|)^(1/N) with c_n = V^-1 (u_n - u*) in J's eigenvector basis V
            (largest component); equals max |lambda| if the walk follows J.
        linear_error: max_n |u_n - u* - J^n d_0| / max_n |J^n d_0|.
    """

    deviations: np.ndarray
    predicted: np.ndarray
    growth: float
    linear_error: float


def perturbation_check(gait: SlipGait, tol: Tolerances, steps: int = 12, size: float = 1e-5,
                       limit: float = 1e-3) -> PerturbationCheck:
    """Walk up to ``steps`` steps from a perturbed fixed point and compare with the Jacobian.

    The walk stops early when the deviation exceeds ``limit`` (an unstable gait) or the walk fails.
    """
    w, V = np.linalg.eig(gait.jacobian)
    v = np.real(V[:, int(np.argmax(np.abs(w)))])
    d0 = size * v / np.linalg.norm(v)
    u, d_lin = gait.fixed_point + d0, d0.copy()
    dev, pred, err = [d0], [size], [0.0]
    for _ in range(steps):
        try:
            u = return_map(gait.model, u, gait.energy, tol)
        except SimulationError:
            break
        d_lin = gait.jacobian @ d_lin
        dev.append(u - gait.fixed_point)
        pred.append(float(np.linalg.norm(d_lin)))
        err.append(float(np.linalg.norm(dev[-1] - d_lin)))
        if np.linalg.norm(dev[-1]) > limit:
            break
    n = max(len(dev) - 1, 1)
    coords = np.abs(np.linalg.solve(V, np.array(dev).T))
    growth = float((np.max(coords[:, -1]) / np.max(coords[:, 0])) ** (1.0 / n))
    return PerturbationCheck(np.linalg.norm(np.array(dev), axis=1), np.array(pred), growth,
                             float(max(err) / max(pred)))
