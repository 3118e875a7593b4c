"""The fit stage: recovery of known parameters, exact data, ECWF against CWF, reproducibility."""

import numpy as np
import pytest

from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.model.outputs.walking_functions import CWF
from hzd_cli.stages.fit import fit_subject
from tests.support.synthetic import KNOWN, synthetic_subject


def test_recovers_known_parameters_from_noisy_outputs():
    subject = synthetic_subject(noise=0.002, seed=1)
    result = fit_subject(subject, COMBINATIONS["Y6"], "cwf", seed=0)
    assert result.fits["p_hip_lin"].params[0] == pytest.approx(KNOWN["v"], rel=0.01)
    for name in ("theta_hip", "theta_sk", "theta_nsk"):
        a = result.fits[name].params
        curve_true = CWF().value(result.t, KNOWN[name])
        assert np.max(np.abs(result.curve(name) - curve_true)) < 0.004, name
        assert a[1] == pytest.approx(KNOWN[name][1], rel=0.05), name
        assert result.fits[name].correlation > 0.99


def test_exact_data_is_fitted_exactly():
    subject = synthetic_subject(noise=0.0)
    result = fit_subject(subject, ("theta_sk", "theta_nsk"), "cwf")
    for name in ("theta_sk", "theta_nsk"):
        np.testing.assert_allclose(result.fits[name].params, KNOWN[name], rtol=1e-6, atol=1e-8)
        assert result.fits[name].cost < 1e-14


def test_ecwf_is_never_worse_than_cwf():
    subject = synthetic_subject(noise=0.004, seed=5)
    cwf = fit_subject(subject, ("theta_hip", "theta_sk", "theta_nsk"), "cwf")
    ecwf = fit_subject(subject, ("theta_hip", "theta_sk", "theta_nsk"), "ecwf")
    for name in cwf.fits:
        assert ecwf.fits[name].cost <= cwf.fits[name].cost * (1 + 1e-9), name


def test_same_seed_same_result():
    subject = synthetic_subject(noise=0.003, seed=2)
    a = fit_subject(subject, ("theta_sk",), "cwf", seed=7).fits["theta_sk"].params
    b = fit_subject(subject, ("theta_sk",), "cwf", seed=7).fits["theta_sk"].params
    np.testing.assert_array_equal(a, b)
