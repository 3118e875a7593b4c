"""TaylorJet: every derivative against central differences of second-order Jet evaluations.

The plain value functions are the same expressions evaluated on :class:`hzd_cli.model.outputs.jet.Jet`
(an independent implementation that gives the value, J v and J a + drift exactly): the
Taylor jet's rate_q, acc_q and acc_v must be their central differences in q and v.
"""

import numpy as np
import pytest

from hzd_cli.model.outputs import jet, taylor_jet
from hzd_cli.model.outputs.jet import Jet
from hzd_cli.model.outputs.taylor_jet import TaylorJet, apply, chain
from tests.support.derivative_checks import central_difference, check

NV = 5
C = np.random.default_rng(7).standard_normal((3, NV)) / np.sqrt(NV)


def expression(x1, x2, x3, lib):
    """A test function of three jets using every operation, written once for both jet kinds."""
    slope = (x1 * lib.sin(x2) + 2.0) / (1.5 - lib.cos(x3) / (x1 * x1 + 1.0))
    pitch = lib.atan2(x2 - 0.3 * x1, 1.0 + x3 * x3)
    return -(slope * pitch) + 2.0 / (x2 + 3.0) - x3 / 3.0 + 0.5 * x1 - (1.0 - x2) * 2.0


def on_jets(q, v):
    return expression(*(Jet(float(c @ q), c, float(c @ v), 0.0) for c in C), jet)


def on_taylor_jets(q, v, a):
    return expression(*(TaylorJet.linear(c, q, v, a) for c in C), taylor_jet)


def value(q):
    return on_jets(q, np.zeros(NV)).value


def rate(q, v):
    return on_jets(q, v).rate


def acceleration(q, v, a):
    y = on_jets(q, v)
    return y.J @ a + y.drift


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_derivative_matches_central_differences(seed):
    rng = np.random.default_rng(seed)
    q, v, a = rng.standard_normal(NV), rng.standard_normal(NV), 2.0 * rng.standard_normal(NV)
    y = on_taylor_jets(q, v, a)
    reference = on_jets(q, v)
    assert abs(y.value - value(q)) < 1e-14
    assert abs(y.rate - reference.rate) < 1e-12 and abs(y.acc - acceleration(q, v, a)) < 1e-12
    assert abs(y.drift(a) - reference.drift) < 1e-12
    check("taylor_jet J", y.J, central_difference(value, q))
    check("taylor_jet rate_q", y.rate_q, central_difference(lambda x: rate(x, v), q))
    check("taylor_jet acc_q", y.acc_q, central_difference(lambda x: acceleration(x, v, a), q))
    check("taylor_jet acc_v", y.acc_v, central_difference(lambda x: acceleration(q, x, a), v))
    check("taylor_jet acc_a = J", y.J, central_difference(lambda x: acceleration(q, v, x), a))


def test_apply_with_third_derivative_matches_central_differences():
    """exp through apply(x, g, g1, g2, g3) against exp through Jet's second-order apply."""
    rng = np.random.default_rng(3)
    q, v, a = rng.standard_normal(NV), rng.standard_normal(NV), rng.standard_normal(NV)
    x = TaylorJet.linear(C[0], q, v, a) * TaylorJet.linear(C[1], q, v, a)
    e = np.exp(x.value)
    y = apply(x, e, e, e, e)

    def plain(q, v):
        xj = Jet(float(C[0] @ q), C[0], float(C[0] @ v), 0.0) * Jet(float(C[1] @ q), C[1], float(C[1] @ v), 0.0)
        g = np.exp(xj.value)
        return jet.apply(xj, g, g, g)

    check("apply acc_q", y.acc_q, central_difference(lambda s: plain(s, v).J @ a + plain(s, v).drift, q))
    check("apply acc_v", y.acc_v, central_difference(lambda s: plain(q, s).J @ a + plain(q, s).drift, v))
    check("apply rate_q", y.rate_q, central_difference(lambda s: plain(s, v).rate, q))


def test_floats_on_either_side_and_unary_minus():
    rng = np.random.default_rng(4)
    q, v, a = rng.standard_normal(NV), rng.standard_normal(NV), rng.standard_normal(NV)
    x = TaylorJet.linear(C[0], q, v, a) * TaylorJet.linear(C[1], q, v, a) + 2.0
    for combined, expected in [(2.0 - x, -(x - 2.0)), (3.0 / x, x.reciprocal() * 3.0), (x / 4.0, 0.25 * x),
                               (1.0 + x, x + 1.0), (x * 2.0, x + x)]:
        for field in TaylorJet.FIELDS:
            np.testing.assert_allclose(getattr(combined, field), getattr(expected, field), rtol=1e-14, atol=1e-14)
    unit = x / x
    assert abs(unit.value - 1.0) < 1e-15
    for field in ("J", "rate_q", "acc_q", "acc_v"):
        assert np.abs(getattr(unit, field)).max() < 1e-13


def test_product_follows_the_written_out_formulas_and_constant_and_linear_are_exact():
    rng = np.random.default_rng(5)
    q, v, a = rng.standard_normal(NV), rng.standard_normal(NV), rng.standard_normal(NV)
    x = taylor_jet.sin(TaylorJet.linear(C[0], q, v, a))
    w = taylor_jet.cos(TaylorJet.linear(C[1], q, v, a))
    product = x * w
    expected = {"value": x.value * w.value, "J": w.value * x.J + x.value * w.J,
                "rate": w.value * x.rate + x.value * w.rate,
                "rate_q": w.value * x.rate_q + x.value * w.rate_q + w.rate * x.J + x.rate * w.J,
                "acc": w.value * x.acc + x.value * w.acc + 2.0 * x.rate * w.rate,
                "acc_q": w.value * x.acc_q + x.value * w.acc_q + w.acc * x.J + x.acc * w.J
                + 2.0 * (w.rate * x.rate_q + x.rate * w.rate_q),
                "acc_v": w.value * x.acc_v + x.value * w.acc_v + 2.0 * (w.rate * x.J + x.rate * w.J)}
    for field in TaylorJet.FIELDS:
        np.testing.assert_allclose(getattr(product, field), expected[field], rtol=1e-13, atol=1e-14)
    line = TaylorJet.linear(C[2], q, v, a)
    assert (line.value, line.rate, line.acc) == (C[2] @ q, C[2] @ v, C[2] @ a)
    assert not line.rate_q.any() and not line.acc_q.any() and not line.acc_v.any()
    constant = TaylorJet.constant(1.5, NV)
    assert constant.value == 1.5 and not (constant.J.any() or constant.acc_q.any())


def test_functions_pass_numbers_through():
    t = np.linspace(-1.0, 1.0, 5)
    np.testing.assert_array_equal(taylor_jet.sin(t), np.sin(t))
    np.testing.assert_array_equal(taylor_jet.cos(t), np.cos(t))
    np.testing.assert_array_equal(taylor_jet.atan2(t, 1.0 + t * t), np.arctan2(t, 1.0 + t * t))


def test_chain_of_one_and_three_arguments_matches_the_operators():
    """chain for g = x1 x2 x3 (its only third derivative g_123 = 1) and for g = x1^3 against products."""
    rng = np.random.default_rng(6)
    q, v, a = rng.standard_normal(NV), rng.standard_normal(NV), rng.standard_normal(NV)
    x1, x2, x3 = (taylor_jet.sin(TaylorJet.linear(c, q, v, a)) for c in C)
    u1, u2, u3 = x1.value, x2.value, x3.value
    hess = ((0.0, u3, u2), (u3, 0.0, u1), (u2, u1, 0.0))
    third = [[[1.0 if {i, j, k} == {0, 1, 2} else 0.0 for k in range(3)] for j in range(3)] for i in range(3)]
    via_chain = chain((x1, x2, x3), u1 * u2 * u3, (u2 * u3, u1 * u3, u1 * u2), hess, third)
    for field in TaylorJet.FIELDS:
        np.testing.assert_allclose(getattr(via_chain, field), getattr(x1 * x2 * x3, field), rtol=1e-13, atol=1e-14)
    cube = chain((x1,), u1**3, (3.0 * u1**2,), ((6.0 * u1,),), (((6.0,),),))     # one argument: apply
    for field in TaylorJet.FIELDS:
        np.testing.assert_allclose(getattr(cube, field), getattr(x1 * x1 * x1, field), rtol=1e-13, atol=1e-14)
