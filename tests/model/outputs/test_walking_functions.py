"""Walking functions: analytic time derivatives and parameter gradients against finite differences."""

import numpy as np
import pytest

from hzd_cli.model.outputs.walking_functions import CWF, ECWF, Linear

T = np.linspace(0.0, 0.6, 31)
PARAMS = {
    "linear": np.array([1.1969]),
    "cwf": np.array([0.2021, 7.8404, 0.2248, -0.8070, 0.1871]),
    "ecwf": np.array([-0.1739, 13.6644, 0.0397, 3.3222, 0.05, 9.0, 0.3332]),
}


@pytest.mark.parametrize("fn", [Linear(), CWF(), ECWF()], ids=lambda f: f.name)
def test_time_derivatives_match_central_differences(fn):
    a = PARAMS[fn.name]
    h = 1e-5
    d1 = (fn.value(T + h, a) - fn.value(T - h, a)) / (2 * h)
    d2 = (fn.value(T + h, a) - 2 * fn.value(T, a) + fn.value(T - h, a)) / h**2
    np.testing.assert_allclose(fn.d1(T, a), d1, atol=1e-7)
    np.testing.assert_allclose(fn.d2(T, a), d2, atol=2e-3)
    np.testing.assert_allclose(fn.d2(T, a), (fn.d1(T + h, a) - fn.d1(T - h, a)) / (2 * h), atol=1e-6)


@pytest.mark.parametrize("fn", [Linear(), CWF(), ECWF()], ids=lambda f: f.name)
def test_parameter_gradient_matches_central_differences(fn):
    a = PARAMS[fn.name]
    grad = fn.gradient(T, a)
    assert grad.shape == (T.size, fn.n_params)
    for i in range(fn.n_params):
        e = np.zeros_like(a)
        e[i] = 1e-6
        fd = (fn.value(T, a + e) - fn.value(T, a - e)) / 2e-6
        np.testing.assert_allclose(grad[:, i], fd, atol=1e-7, err_msg=fn.param_names[i])


def test_ecwf_kappa_is_zhao_26():
    a = PARAMS["ecwf"]
    kappa = 2 * a[3] * a[4] * a[5] / (a[1] ** 2 + a[3] ** 2 + a[5] ** 2)
    t = 0.3
    expected = (np.exp(-a[3] * t) * (a[0] * np.cos(a[1] * t) + a[2] * np.sin(a[1] * t))
                + a[4] * np.cos(a[5] * t) + kappa * np.sin(a[5] * t) + a[6])
    assert ECWF().value(t, a) == pytest.approx(expected, rel=1e-14)


def test_ecwf_with_zero_forcing_is_the_cwf():
    a = PARAMS["cwf"]
    e = np.array([a[0], a[1], a[2], a[3], 0.0, 4.0, a[4]])
    np.testing.assert_allclose(ECWF().value(T, e), CWF().value(T, a), atol=1e-15)


@pytest.mark.parametrize("fn", [CWF(), ECWF()], ids=lambda f: f.name)
def test_linear_basis_reproduces_the_function(fn):
    a = PARAMS[fn.name]
    nl = a[list(fn.nonlinear_index)]
    lin = np.delete(a, list(fn.nonlinear_index))
    np.testing.assert_allclose(fn.linear_basis(T, nl) @ lin, fn.value(T, a), atol=1e-14)
    np.testing.assert_array_equal(fn.assemble(nl, lin), a)
