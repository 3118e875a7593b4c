"""Fitting one walking function to a reference curve (:mod:`hzd_cli.model.outputs.function_fit`)."""

import numpy as np
import pytest


@pytest.mark.parametrize("name", ["cwf", "ecwf"])
def test_a_constant_reference_is_fitted_by_a_decaying_function(name):
    """Zhao's upright torso (theta_tor = 0, no trunk markers): every decay rate fits a constant,
    but a growing one (the first grid point, a4 = -8) made the torso's a1 amplify by e^(8 tau)."""
    from hzd_cli.model.outputs.function_fit import fit_function
    from hzd_cli.model.outputs.walking_functions import walking_function
    fn = walking_function(name)
    t = np.linspace(0.0, 0.55, 60)
    for value in (0.0, 0.3):
        fit = fit_function(fn, t, np.full(t.size, value))
        assert np.allclose(fn.value(t, fit.params), value, atol=1e-14)
        assert fit.params[3] > 0.0
        sensitivity = np.abs(fn.gradient(t, fit.params))
        assert np.max(sensitivity[:, [0, 2]]) <= 1.0 + 1e-12     # exp(-a4 t) (cos, sin)
        assert np.max(sensitivity) <= 2.0                       # no exponential growth anywhere
