"""The solver variables b = a2 a3 of the damped walking functions: the map, its derivative, the limit."""

import numpy as np

from hzd_cli.model.optimization.damped_limit import DampedLimitVariables
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.walking_functions import walking_function

CWF = np.array([0.12, 7.8, 0.9, 20.5, 0.19])
ECWF = np.array([0.05, 6.0, -0.4, 3.0, 0.02, 11.0, 0.3])
GAIT = Gait("p_hip", 0.9, ("theta_sk", "theta_hip"), {"theta_sk": "cwf", "theta_hip": "ecwf"},
            {"theta_sk": CWF, "theta_hip": ECWF})


def test_b_replaces_a3_of_each_damped_output_and_maps_back():
    v = DampedLimitVariables(GAIT)
    x = GAIT.vector()
    z = v.to_solver(x)
    assert list(v.a3) == [3, 8]                              # after v_hip: a3 of the CWF, then of the ECWF
    assert z[3] == CWF[1] * CWF[2] and z[8] == ECWF[1] * ECWF[2]
    assert np.array_equal(np.delete(z, v.a3), np.delete(x, v.a3))
    assert np.allclose(v.to_gait(z), x, rtol=1e-15, atol=0.0)


def test_the_jacobian_is_that_of_the_map_back():
    v = DampedLimitVariables(GAIT)
    z = v.to_solver(GAIT.vector())
    h = 1e-6
    columns = [(v.to_gait(z + h * e) - v.to_gait(z - h * e)) / (2 * h) for e in np.eye(z.size)]
    assert np.allclose(v.jacobian(z), np.column_stack(columns), rtol=1e-8, atol=1e-10)


def test_a_frequency_near_zero_is_the_critically_damped_function():
    """a2 -> 0 at fixed b: the CWF evaluated with a3 = b / a2 is exp(-a4 t)(a1 + b t) + a5 to rounding,
    its rate too; at a2 = 0 exactly the map back stays finite."""
    a1, b, a4, a5 = 0.12, 9.42, 20.5, 0.19
    t = np.linspace(0.0, 0.6, 31)
    cwf = walking_function("cwf")
    for a2 in (1e-4, 1e-7):
        a = np.array([a1, a2, b / a2, a4, a5])
        assert np.allclose(cwf.value(t, a), np.exp(-a4 * t) * (a1 + b * t) + a5, rtol=1e-9, atol=1e-12)
        rate = np.exp(-a4 * t) * (b - a4 * (a1 + b * t))
        assert np.allclose(cwf.d1(t, a), rate, rtol=1e-7, atol=1e-10)
    v = DampedLimitVariables(GAIT)
    z = v.to_solver(GAIT.vector())
    z[2] = 0.0
    assert np.all(np.isfinite(v.to_gait(z))) and np.all(np.isfinite(v.jacobian(z)))
