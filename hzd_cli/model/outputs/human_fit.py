"""The walking functions fitted to a subject's human outputs, as a gait (Ames (12), Zhao (26)).

The velocity-modulating output takes the line v_hip t, each position output its CWF or ECWF,
each fitted alone (the cost (11) is a sum over outputs): the unconstrained human-like gait
that the constrained problems start from.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.function_fit import FunctionFit, fit_function
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.outputs.walking_functions import WalkingFunction, walking_function


def function_for(name: str, position_function: str) -> WalkingFunction:
    """Walking function of an output: linear for velocity-modulating outputs, else the chosen one."""
    return walking_function("linear" if output(name).velocity_modulating else position_function)


def fit_outputs(data: HumanOutputs, names: tuple[str, ...], function: str, *, seed: int = 0,
                starts: int = 8) -> dict[str, FunctionFit]:
    """The least-squares fit of each output's walking function to its samples."""
    return {name: fit_function(function_for(name, function), data.t, data.y[name], seed=seed, starts=starts)
            for name in names}


def fitted_gait(data: HumanOutputs, names: tuple[str, ...], function: str, *, seed: int = 0,
                starts: int = 8) -> Gait:
    """The gait of the fits: ``names[0]`` is the velocity-modulating output, the rest position outputs."""
    fits = fit_outputs(data, names, function, seed=seed, starts=starts)
    return Gait(names[0], float(fits[names[0]].params[0]), names[1:], {n: function for n in names[1:]},
                {n: np.asarray(fits[n].params, dtype=float) for n in names[1:]})
