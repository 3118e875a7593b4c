"""A gait: the parameters of the human-inspired outputs of every domain.

Ames (13)-(16), Jiang (4)-(8), Zhao (27)-(31): the velocity-modulating output y_sa
(p_hip or its linearization) gives the relative degree one output
y1 = d/dt y_sa - v_hip and the state-based time tau = (y_sa(q) - y_sa(q+)) / v_hip; the
position outputs give the relative degree two outputs y2 = y_a(q) - y_d(tau(q), alpha)
with the walking function (CWF or ECWF) of each. One parameter set serves the whole
step (Zhao Sect. IV-C); a domain uses the outputs its actuation affords.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.walking_functions import WalkingFunction, walking_function


@dataclass
class Gait:
    """Walking-function parameters of a gait.

    Attributes:
        velocity_output: Name of y_sa (``p_hip`` or ``p_hip_lin``).
        v_hip: Desired hip velocity v_hip [m/s] (Ames (13)).
        outputs: Position output names, in order (the y2 of Ames (14)).
        functions: Output name -> walking function name (``cwf``/``ecwf``).
        params: Output name -> parameters alpha of its walking function.
        domain_outputs: Per domain, the position outputs it controls (None: all).
        tau_offset: y_sa(theta+) of Ames (15) [m], a constant: the value at the post-impact
            configuration R vartheta(alpha) of the gait's fixed point, so that the closed loop
            is autonomous and Z_alpha one fixed surface. None: re-read at every impact.
    """

    velocity_output: str
    v_hip: float
    outputs: tuple[str, ...]
    functions: dict[str, str]
    params: dict[str, np.ndarray]
    domain_outputs: list[tuple[str, ...]] | None = None
    tau_offset: float | None = None

    def __post_init__(self) -> None:
        if not output(self.velocity_output).velocity_modulating:
            raise KeyError(f"'{self.velocity_output}' is not a velocity-modulating output (p_hip, p_hip_lin)")
        for name in self.outputs:
            if output(name).velocity_modulating:
                raise KeyError(f"'{name}' is velocity-modulating; it cannot be a position output")
            if name not in self.params or name not in self.functions:
                raise KeyError(f"no walking-function parameters for output '{name}'")
            n = walking_function(self.functions[name]).n_params
            self.params[name] = np.asarray(self.params[name], dtype=float)
            if self.params[name].shape != (n,):
                raise ValueError(f"output '{name}': {self.functions[name]} needs {n} parameters")

    def function(self, name: str) -> WalkingFunction:
        return walking_function(self.functions[name])

    def outputs_of(self, domain_index: int) -> tuple[str, ...]:
        """Position outputs used in a domain."""
        return self.outputs if self.domain_outputs is None else self.domain_outputs[domain_index]

    def desired(self, name: str, tau: float) -> tuple[float, float, float]:
        """y_d, dy_d/dtau, d2y_d/dtau2 of one output at time tau [s]."""
        return self.function(name).derivatives(float(tau), self.params[name])

    def vector(self) -> np.ndarray:
        """All parameters stacked: (v_hip, alpha_1, alpha_2, ...), the optimizer's variable."""
        return np.concatenate([[self.v_hip]] + [self.params[n] for n in self.outputs])

    def with_vector(self, x: np.ndarray) -> "Gait":
        """A copy with parameters from a stacked vector (see :meth:`vector`)."""
        params, k = {}, 1
        for name in self.outputs:
            n = self.function(name).n_params
            params[name] = np.asarray(x[k:k + n], dtype=float)
            k += n
        return Gait(self.velocity_output, float(x[0]), self.outputs, dict(self.functions), params,
                    self.domain_outputs, self.tau_offset)

    def with_domain_outputs(self, domain_outputs: list[tuple[str, ...]] | None) -> "Gait":
        """A copy with per-domain output subsets (each a subset of ``outputs``)."""
        for names in domain_outputs or []:
            missing = [n for n in names if n not in self.outputs]
            if missing:
                raise KeyError(f"a domain controls output '{missing[0]}', which the gait does not define")
        return Gait(self.velocity_output, self.v_hip, self.outputs, dict(self.functions), dict(self.params),
                    domain_outputs, self.tau_offset)

    def with_tau_offset(self, offset: float | None) -> "Gait":
        """A copy with another tau offset."""
        return Gait(self.velocity_output, self.v_hip, self.outputs, dict(self.functions), dict(self.params),
                    self.domain_outputs, offset)

    def to_dict(self) -> dict:
        """Plain mapping (for YAML gait files and artifacts)."""
        data = {"velocity_output": self.velocity_output, "v_hip": self.v_hip,
                "outputs": {n: {"function": self.functions[n], "params": self.params[n].tolist()} for n in self.outputs}}
        if self.tau_offset is not None:
            data["tau_offset"] = self.tau_offset
        return data
