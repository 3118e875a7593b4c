"""The costs of the gait problems: how close the gait is to its reference.

* human data, Zhao (57) (Ames (11) with Ames's per-output weights): the walking functions of
  alpha against the human outputs over the human step's time;
* SLIP, Zhao (59): the robot's centre of mass along its transcribed step against the SLIP gait's.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.optimization.collocation.closed_loop_rows import parameter_slices
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.outputs.walking_functions import walking_function


def human_data_cost(data: HumanOutputs):
    """Zhao (57): sum over outputs i and samples k of beta_i (y_i^d(t^H_k, alpha_i) - y_i^H[k])^2."""

    def cost(problem, z: np.ndarray) -> tuple[float, np.ndarray]:
        gait = problem.gait(z)
        slices = parameter_slices(gait)
        grad = np.zeros(problem.n)
        alpha = problem.layout["alpha"].start
        total = 0.0
        terms = {gait.velocity_output: ("linear", np.array([gait.v_hip]), slices["v_hip"]),
                 **{n: (gait.functions[n], gait.params[n], slices[n]) for n in gait.outputs}}
        for name, (function, params, where) in terms.items():
            if name not in data.y:
                continue
            fn = walking_function(function)
            r = fn.value(data.t, params) - data.y[name]
            total += data.weight[name] * float(r @ r)
            grad[alpha + where.start:alpha + where.stop] += 2.0 * data.weight[name] * (fn.gradient(data.t, params).T @ r)
        return total, grad

    return cost
