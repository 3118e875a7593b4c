"""Human output data of one step and the human-data-based cost, Ames (11) / Jiang (9).

Cost_HD(alpha) = sum_k sum_i beta_i (y_i^d(t^H[k], alpha_i) - y_i^H[k])^2 with the weight
beta_i = 1 / (max_k y_i^H[k] - min_k y_i^H[k]) of each output. Velocity-modulating
outputs (p_hip, its linearization) are taken relative to their value at heel strike,
because y_H,1 = v t starts at zero (Ames Sect. 4, footnote 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.human.subject import Subject
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_kinematics import HumanKinematics
from hzd_cli.model.outputs.walking_functions import WalkingFunction, walking_function

#: Range [rad or m] that weights a constant reference (the upright trunk of theta_tor).
CONSTANT_REFERENCE_RANGE = 0.1


@dataclass
class HumanOutputs:
    """Sampled human outputs of one step.

    Attributes:
        t: Sample times t^H[k] from heel strike, shape (K,), [s].
        y: Output name -> samples y^H[k], shape (K,).
        weight: Output name -> beta = 1/(max - min).
    """

    t: np.ndarray
    y: dict[str, np.ndarray]
    weight: dict[str, float]

    @classmethod
    def of_subject(cls, subject: Subject, names: tuple[str, ...]) -> "HumanOutputs":
        """Evaluate the named outputs on a subject's mean step."""
        kin = HumanKinematics.of_subject(subject)
        y: dict[str, np.ndarray] = {}
        for name in names:
            values = np.asarray(output(name)(kin), dtype=float)
            if output(name).velocity_modulating:
                values = values - values[0]
            y[name] = values
        weight = {n: 1.0 / max(float(np.ptp(v)), CONSTANT_REFERENCE_RANGE) for n, v in y.items()}
        return cls(t=np.asarray(subject.t, dtype=float), y=y, weight=weight)

    @property
    def duration(self) -> float:
        """t^H[K], the duration of the step [s]."""
        return float(self.t[-1])

    def error(self, name: str, fn: WalkingFunction, params: np.ndarray) -> np.ndarray:
        """y_i^d(t_k) - y_i^H[k] of one output, shape (K,)."""
        return fn.value(self.t, params) - self.y[name]

    def output_cost(self, name: str, fn: WalkingFunction, params: np.ndarray) -> float:
        """beta_i sum_k (y_i^d - y_i^H)^2 for one output (inf where it overflows: a solver's trial point)."""
        r = self.error(name, fn, params)
        with np.errstate(over="ignore"):
            return float(self.weight[name] * r @ r)

    def residuals(self, functions: dict[str, WalkingFunction], params: dict[str, np.ndarray]) -> np.ndarray:
        """Cost_HD as a sum of squares: sqrt(beta_i) (y_i^d(t_k) - y_i^H[k]) for the outputs in
        ``params`` in their order, shape (n_outputs K,); ``cost`` is its squared norm."""
        return np.concatenate([np.sqrt(self.weight[n]) * self.error(n, functions[n], params[n]) for n in params])

    def residual_jacobian(self, functions: dict[str, WalkingFunction], params: dict[str, np.ndarray]) -> np.ndarray:
        """d residuals / d(params of each output, in order), block diagonal, shape (n_outputs K, sum n_params)."""
        from scipy.linalg import block_diag
        return block_diag(*[np.sqrt(self.weight[n]) * functions[n].gradient(self.t, params[n]) for n in params])

    def cost(self, functions: dict[str, WalkingFunction], params: dict[str, np.ndarray]) -> float:
        """Cost_HD of Ames (11) over the outputs in ``params``."""
        return sum(self.output_cost(n, functions[n], params[n]) for n in params)

    def cost_gradient(self, name: str, fn: WalkingFunction, params: np.ndarray) -> np.ndarray:
        """d/dalpha_i of one output's cost term, shape (n_params,)."""
        r = self.error(name, fn, params)
        return 2.0 * self.weight[name] * (fn.gradient(self.t, params).T @ r)

    def correlation(self, name: str, fn: WalkingFunction, params: np.ndarray) -> float:
        """Pearson correlation of the fitted function with the data (Ames Table 1 'Cor.'); NaN for a
        constant reference (the upright trunk), where it is undefined."""
        if np.ptp(self.y[name]) == 0.0:
            return float("nan")
        return float(np.corrcoef(fn.value(self.t, params), self.y[name])[0, 1])


def gait_terms(gait: Gait) -> tuple[dict[str, WalkingFunction], dict[str, np.ndarray]]:
    """Each output's walking function and parameters as the cost compares them with the data:
    the velocity-modulating output as the line v_hip t (its data start at zero), the position
    outputs with their CWF/ECWF."""
    functions = {gait.velocity_output: walking_function("linear"), **{n: gait.function(n) for n in gait.outputs}}
    return functions, {gait.velocity_output: np.array([gait.v_hip]), **gait.params}
