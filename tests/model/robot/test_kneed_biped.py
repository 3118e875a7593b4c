"""The kneed biped's dynamics against an independent Lagrangian derivation (sympy)."""

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.robot.kneed_biped import WINTER_COM, WINTER_GYRATION

G = 9.81


def lagrangian_terms(p):
    """M(q) and G(q) of the floating kneed biped q = (x, z, phi_lt, k_l, phi_rt, k_r) by hand.

    Absolute pitches are counter-clockwise from the downward vertical: a point at distance
    d below the top of a segment of pitch phi sits at top + d (sin phi, -cos phi).
    """
    q = sp.symbols("x z plt kl prt kr")
    qd = sp.symbols("xd zd pltd kld prtd krd")
    x, z, plt, kl, prt, kr = q
    if p.placement == "ames":
        dt, dc, It, Ic = p.thigh / 2, p.calf / 2, 0.0, 0.0
    else:
        dt, dc = WINTER_COM["thigh"] * p.thigh, WINTER_COM["calf"] * p.calf
        It = p.m_thigh * (WINTER_GYRATION["thigh"] * p.thigh) ** 2
        Ic = p.m_calf * (WINTER_GYRATION["calf"] * p.calf) ** 2
    hip = sp.Matrix([x, z])
    bodies = [(p.m_hip, hip, None, 0.0)]
    for thigh_pitch, knee in ((plt, kl), (prt, kr)):
        shank_pitch = thigh_pitch - knee
        u_t = sp.Matrix([sp.sin(thigh_pitch), -sp.cos(thigh_pitch)])
        u_c = sp.Matrix([sp.sin(shank_pitch), -sp.cos(shank_pitch)])
        bodies.append((p.m_thigh, hip + dt * u_t, thigh_pitch, It))
        bodies.append((p.m_calf, hip + p.thigh * u_t + dc * u_c, shank_pitch, Ic))
    T, V = 0, 0
    for m, pos, pitch, inertia in bodies:
        vel = pos.jacobian(q) * sp.Matrix(qd)
        T += sp.Rational(1, 2) * m * (vel.T * vel)[0]
        if pitch is not None:
            w = (sp.Matrix([pitch]).jacobian(q) * sp.Matrix(qd))[0]
            T += sp.Rational(1, 2) * inertia * w**2
        V += m * G * pos[1]
    M = sp.hessian(T, qd)
    Gv = sp.Matrix([V]).jacobian(q).T
    return sp.lambdify(q, M, "numpy"), sp.lambdify(q, Gv, "numpy")


@pytest.mark.parametrize("placement", ["ames", "winter"])
def test_inertia_and_gravity_equal_the_lagrangian_derivation(placement):
    params = published_parameters("ames_s1", placement)
    robot = load_robot("kneed_biped", params)
    M_fn, G_fn = lagrangian_terms(params)
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(-1.2, 1.2, robot.nq)
        M = pin.crba(robot.model, robot.dynamics_data, q)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(robot.model, robot.dynamics_data, q)
        np.testing.assert_allclose(M, np.array(M_fn(*q), dtype=float), atol=1e-10, rtol=0)
        np.testing.assert_allclose(g, np.array(G_fn(*q), dtype=float).ravel(), atol=1e-10, rtol=0)
