"""Walking functions: third time derivative and parameter Jacobians against central differences."""

import numpy as np
import pytest

from hzd_cli.model.outputs.walking_functions import CWF, ECWF, Linear
from tests.support.derivative_checks import central_difference, check
from tests.support.synthetic import KNOWN

#: (function, parameters): Jiang Table II magnitudes; the ECWF adds a forced response (a5, a6).
CASES = {"linear": (Linear(), np.array([0.95])),
         "cwf": (CWF(), KNOWN["theta_sk"]),
         "ecwf": (ECWF(), np.array([-0.17, 13.7, 0.04, 3.3, 0.12, 9.5, 0.33]))}
TIMES = np.linspace(0.0, 0.6, 13)
#: Step in t and a: the functions vary on scales of 1/a2 (0.07 s) and a.
STEP = 1e-5


@pytest.fixture(params=list(CASES))
def case(request):
    return request.param


def test_third_time_derivative(case):
    f, a = CASES[case]
    fd = np.array([(f.d2(t + STEP, a) - f.d2(t - STEP, a)) / (2 * STEP) for t in TIMES])
    check(f"{case} d3", f.d3(TIMES, a), fd)
    assert f.d3(TIMES, a).shape == TIMES.shape and np.ndim(f.d3(0.3, a)) == 0
    if case != "linear":
        assert np.abs(f.d3(TIMES, a)).max() > 1.0      # not a function without a third derivative


def test_parameter_jacobians_match_central_differences(case):
    f, a = CASES[case]
    jacobians = f.parameter_jacobians(TIMES, a)
    for label, exact, g in zip(("dy/da", "d(dy/dt)/da", "d(d2y/dt2)/da"), jacobians, (f.value, f.d1, f.d2)):
        assert exact.shape == (TIMES.size, f.n_params)
        check(f"{case} {label}", exact, central_difference(lambda p: g(TIMES, p), a, STEP))
    np.testing.assert_allclose(jacobians[0], f.gradient(TIMES, a), rtol=1e-12, atol=1e-14)


def test_scalar_time_gives_rows_of_the_array_result(case):
    f, a = CASES[case]
    rows = f.parameter_jacobians(TIMES, a)
    for k, t in enumerate(TIMES):
        for scalar, array in zip(f.parameter_jacobians(float(t), a), rows):
            assert scalar.shape == (f.n_params,)
            np.testing.assert_allclose(scalar, array[k], rtol=1e-14, atol=1e-15)
