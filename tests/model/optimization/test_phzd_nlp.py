"""Theorem 1 as a SparseNLP: its gradient and Jacobian (every row, including the swing-foot
clearance on PZ_alpha, (C2') and the step length) agree with central differences, also in the
scaled variables IPOPT sees; where (23) has no solution the rows are NaN; the search imposes
clearance where its best start scuffs."""

import numpy as np
import pytest

from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.derivative_check import check_derivatives
from hzd_cli.model.optimization import phzd_nlp, phzd_search
from hzd_cli.model.optimization.phzd_nlp import PHZDNLP, PHZDTargets
from hzd_cli.model.optimization.phzd_search import DENSE_FRACTIONS, PHZDSearch, cost_scale
from hzd_cli.model.optimization.variable_scaling import ScaledVariables
from hzd_cli.model.outputs.definitions import COMBINATIONS
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints
from hzd_cli.stages.fit import fit_subject
from hzd_cli.stages.optimize_theorem1 import start_gait
from tests.support.paths import REPO

SUBJECT = REPO / "data" / "subject1.csv"
#: Largest accepted relative error against central differences.
TOLERANCE = 1e-6
#: Relative difference step: the clearance rows come from Newton solutions accurate to ~1e-11,
#: which at the default step (6e-6) costs the differences ~1e-6; at 3e-5 they are good to ~2e-7.
STEP = 3e-5


@pytest.fixture(scope="module")
def pieces():
    names = COMBINATIONS["Y1"]
    subject = read_subject_csv(SUBJECT)
    system = HybridSystem(RobotChoice.resolve("kneed_biped", SUBJECT, None, "ames").build(), "full")
    data = HumanOutputs.of_subject(subject, names)
    return PHZDConstraints(system), data, start_gait(names, fit_subject(subject, names, "cwf"))


def problem(pieces, targets=None):
    constraints, data, template = pieces
    targets = targets or PHZDTargets(full_hzd=True, max_step_time=data.duration, step_length=0.6)
    return PHZDNLP(constraints, data, template, targets, DENSE_FRACTIONS, template.vector())


@pytest.mark.parametrize("perturbation", [0.0, 0.02])
def test_every_derivative_agrees_with_central_differences(pieces, perturbation):
    nlp = problem(pieces)
    x = nlp.x0 * (1.0 + perturbation * np.random.default_rng(1).standard_normal(nlp.n))
    assert np.all(np.isfinite(nlp.constraints(x)))
    worst = check_derivatives(nlp, x, relative_step=STEP)
    print(f"FD phzd_nlp {worst}")
    assert worst.error < TOLERANCE and worst.in_pattern


def test_scaled_variables_keep_the_derivatives_exact(pieces):
    nlp = problem(pieces)
    scaled = ScaledVariables(nlp, cost_scale(pieces[1], pieces[2]))
    assert np.allclose(scaled.x_of(scaled.x0), nlp.x0)
    assert check_derivatives(scaled, relative_step=STEP).error < TOLERANCE


def test_a_speed_target_fixes_v_hip_by_its_bounds(pieces):
    nlp = problem(pieces, PHZDTargets(full_hzd=False, max_step_time=1.0, speed=1.2))
    assert nlp.lbx[0] == nlp.ubx[0] == nlp.x0[0] == 1.2
    assert np.all(np.isinf(nlp.lbx[1:])) and nlp.m == 11 + DENSE_FRACTIONS.size   # C1 3, C2 3, C3, tau twice, impulse, lift-off


def test_rows_are_nan_where_no_guard_configuration_exists(pieces):
    nlp = problem(pieces)
    x = nlp.x0.copy()
    x[1:] *= 50.0                                   # walking functions far outside any reachable pose
    assert nlp.point(x) is None
    assert np.all(np.isnan(nlp.constraints(x))) and np.all(np.isnan(nlp.jacobian_values(x)))
    assert nlp.violation(x) == float("inf")


def test_the_search_imposes_clearance_where_the_best_start_scuffs(pieces, monkeypatch):
    """With 3 cm required the unconstrained optimum scuffs at some of the dense fractions: the
    search adds those rows until every dense fraction clears, at a higher cost."""
    constraints, data, template = pieces
    targets = PHZDTargets(full_hzd=False, max_step_time=data.duration)
    free = PHZDSearch(constraints, data, template, targets).solve(template, starts=1)
    heights = problem(pieces, targets).evaluation(free.gait.vector()).heights
    assert free.success and np.any(heights < 0.03)
    monkeypatch.setattr(phzd_nlp, "MIN_CLEARANCE", 0.03)
    monkeypatch.setattr(phzd_search, "MIN_CLEARANCE", 0.03)
    cleared = PHZDSearch(constraints, data, template, targets).solve(template, starts=1)
    heights = problem(pieces, targets).evaluation(cleared.gait.vector()).heights
    assert cleared.success and np.all(heights >= 0.03 - 1e-8)
    assert cleared.cost > free.cost + 1e-4
