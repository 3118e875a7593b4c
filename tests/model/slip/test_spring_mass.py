"""The SLIP walking model (Zhao Sect. II-B, Geyer et al. 2006): energy, events, fixed points and
their stability."""

import math

import numpy as np
import pytest

from hzd_cli.model.slip.com_trajectory import com_trajectory
from hzd_cli.model.slip.domains import DOUBLE, SINGLE, TOLERANCES, phase_energies
from hzd_cli.model.slip.gait import analyse_gait, gaits_at_energy
from hzd_cli.model.slip.model import SlipModel
from hzd_cli.model.slip.perturbation import perturbation_check
from hzd_cli.model.slip.return_map import (
    return_map,
    section_state,
    step_from_vlo,
    symmetric_apex_heights,
)

TOL = TOLERANCES


#: Geyer's human-like model: 80 kg, 20 kN/m, 1 m.
GEYER = dict(mass=80.0, stiffness=20000.0, rest_length=1.0)


def geyer(angle_deg: float) -> SlipModel:
    return SlipModel(GEYER["mass"], GEYER["stiffness"], GEYER["rest_length"], math.radians(angle_deg))


@pytest.fixture(scope="module")
def stable_geyer():
    """The stable symmetric walk at alpha_TD = 69 deg, E = 840 J (mean speed 1.31 m/s)."""
    gaits = gaits_at_energy(geyer(69.0), 840.0, TOL)
    assert len(gaits) == 1
    return gaits[0]


def test_energy_is_conserved_along_a_step(stable_geyer):
    energies = phase_energies(stable_geyer.model, stable_geyer.phases, samples=200)
    assert np.max(np.abs(energies - 840.0)) / 840.0 < 1e-9


def test_touchdown_and_liftoff_conditions_hold_at_the_events(stable_geyer):
    m = stable_geyer.model
    first, double, last = stable_geyer.phases
    assert [p.domain for p in stable_geyer.phases] == [SINGLE, DOUBLE, SINGLE]
    assert abs(first.end[1] - m.rest_length * math.sin(m.touchdown_angle)) < 1e-10 and first.end[3] < 0
    trailing, leading = double.feet
    assert abs(m.leg_length(double.start, leading) - m.rest_length) < 1e-10          # lands unloaded
    assert abs(m.leg_length(double.end, trailing) - m.rest_length) < 1e-10           # lifts off unloaded
    inside = [double.solution(t) for t in np.linspace(double.t0, double.t1, 50)[1:-1]]
    assert all(m.leg_length(s, f) < m.rest_length for s in inside for f in double.feet)  # both legs push
    assert abs(last.end[0] - leading) < 1e-10                                       # VLO over the new foot
    assert double.feet[1] - double.feet[0] == pytest.approx(stable_geyer.step_length)


def test_geyer_walk_is_stable_and_the_eigenvalues_match_a_perturbed_walk(stable_geyer):
    g = stable_geyer
    assert g.residual < 1e-10 and abs(g.fixed_point[1]) < 1e-9
    assert g.stable and g.spectral_radius == pytest.approx(0.9546, abs=1e-3)
    check = perturbation_check(g, TOL, steps=12)
    assert abs(check.growth - g.spectral_radius) < 1e-3 and check.linear_error < 1e-3
    assert check.deviations[-1] < check.deviations[0]
    slower = gaits_at_energy(geyer(68.0), 795.0, TOL)[0]        # the slower branch, 0.80 m/s
    assert slower.stable and slower.speed == pytest.approx(0.795, abs=1e-3)


def test_outside_the_region_the_walk_is_unstable_or_does_not_exist():
    fast = gaits_at_energy(geyer(69.0), 820.0, TOL)
    assert len(fast) == 1 and not fast[0].stable and fast[0].spectral_radius > 1.1
    assert abs(fast[0].geyer_slope) < 1          # Geyer's 1-D apex map alone would call it stable
    check = perturbation_check(fast[0], TOL, steps=12)
    assert check.growth > 1.1 and check.deviations[-1] > 3 * check.deviations[0]
    assert gaits_at_energy(geyer(60.0), 790.0, TOL) == []
    assert symmetric_apex_heights(geyer(50.0), 800.0, TOL) == []


def test_the_fixed_point_step_repeats(stable_geyer):
    g = stable_geyer
    s0 = section_state(g.model, g.fixed_point, g.energy)
    end = step_from_vlo(g.model, s0, TOL)[-1].end
    assert np.max(np.abs(end[1:] - s0[1:])) < 1e-8
    assert np.max(np.abs(return_map(g.model, g.fixed_point, g.energy, TOL) - g.fixed_point)) < 1e-8
    tr = com_trajectory(g, TOL, rate=500.0)
    assert tr.x[-1] - tr.x[0] == pytest.approx(g.step_length, abs=1e-8)
    assert max(abs(tr.z[-1] - tr.z[0]), abs(tr.xdot[-1] - tr.xdot[0]), abs(tr.zdot[-1] - tr.zdot[0])) < 1e-8
    assert tr.t[-1] == pytest.approx(g.step_time, abs=1e-12) and np.all(np.diff(tr.t) > 0)
    assert set(tr.phase[tr.t < tr.liftoff_time]) == {DOUBLE} and set(tr.phase[tr.t > tr.liftoff_time]) == {SINGLE}


def test_jacobian_does_not_depend_on_the_difference_step(stable_geyer):
    g = stable_geyer
    coarse = analyse_gait(g.model, g.fixed_point[0], g.energy, TOL, fd_step=1e-5)
    assert np.max(np.abs(np.sort_complex(coarse.eigenvalues) - np.sort_complex(g.eigenvalues))) < 1e-6
