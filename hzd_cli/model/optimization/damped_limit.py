"""Solver variables that reach the critically damped limit of the walking functions.

The CWF and the ECWF share the damped oscillator exp(-a4 t) (a1 cos(a2 t) + a3 sin(a2 t))
(Ames (9) y_H,2, Zhao (26)). As a2 -> 0 with b = a2 a3 held, it tends to the critically damped
exp(-a4 t) (a1 + b t), since a3 sin(a2 t) = b t sinc(a2 t): a limit the parameters (a2, a3) reach
only at a3 = infinity. Where a gait problem's optimum lies there, its cost falls along the curve
a2 a3 = b towards a2 = 0 and a solver in (a2, a3) crawls down it without converging: Ames
Theorem 1's under-actuated problem on subject 1 does (docs/performance.md). In (a2, b) that limit
is a point at a finite distance, and the function depends on a2 through a2^2 only (cos and sinc
are even), so a2 = 0 is a stationary point the solver can converge to.

:class:`DampedLimitVariables` maps a gait vector x (:meth:`Gait.vector`) to the solver's z, with
b = a2 a3 in place of each such output's a3, and back, with dx/dz for the chain rule. The gait
keeps Ames's parameters: a converged a2 near zero comes back as a large a3 with a2 a3 = b, which
evaluates to rounding (sin of a small argument keeps its relative precision).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.outputs.gait import Gait

#: Walking functions with the damped oscillator exp(-a4 t)(a1 cos(a2 t) + a3 sin(a2 t)).
DAMPED = ("cwf", "ecwf")
#: Smallest |a2| divided by when mapping b back to a3 (a solver may land on a2 = 0 exactly).
SMALLEST_FREQUENCY = 1e-12


def damped_indices(template: Gait, names: tuple[str, ...]) -> np.ndarray:
    """Indices in the gait vector (:meth:`Gait.vector`: v_hip, then each output's parameters) of the
    parameters ``names`` of every damped output, those its walking function has."""
    indices, k = [], 1
    for output in template.outputs:
        function = template.function(output)
        if function.name in DAMPED:
            indices += [k + function.param_names.index(p) for p in names if p in function.param_names]
        k += function.n_params
    return np.array(indices, dtype=int)


class DampedLimitVariables:
    """The change of variables a3 -> b = a2 a3 for every damped output of a gait template.

    Args:
        template: The gait whose :meth:`~Gait.vector` layout (v_hip, then each output's parameters)
            the variables follow.
    """

    def __init__(self, template: Gait) -> None:
        self.a2 = damped_indices(template, ("a2",))
        self.a3 = self.a2 + 1

    def to_solver(self, x: np.ndarray) -> np.ndarray:
        """z with b = a2 a3 in place of a3."""
        z = np.array(x, dtype=float)
        z[self.a3] = x[self.a2] * x[self.a3]
        return z

    def _frequencies(self, z: np.ndarray) -> np.ndarray:
        a2 = z[self.a2]
        return np.where(np.abs(a2) < SMALLEST_FREQUENCY, np.copysign(SMALLEST_FREQUENCY, a2), a2)

    def to_gait(self, z: np.ndarray) -> np.ndarray:
        """x with a3 = b / a2."""
        x = np.array(z, dtype=float)
        x[self.a3] = z[self.a3] / self._frequencies(z)
        return x

    def jacobian(self, z: np.ndarray) -> np.ndarray:
        """dx/dz (n, n): the identity but for d a3 / d a2 = -b / a2^2 and d a3 / d b = 1 / a2."""
        a2 = self._frequencies(z)
        D = np.eye(z.size)
        D[self.a3, self.a2] = -z[self.a3] / a2**2
        D[self.a3, self.a3] = 1.0 / a2
        return D
