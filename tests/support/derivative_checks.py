"""Shared helpers of the exact-derivative tests: central differences, error measure, robots, states.

Every check prints ``FD <label> <relative error>`` (shown with ``pytest -s``), which is how
the errors quoted in reviews are measured.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from functools import lru_cache

import numpy as np

from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.model.robot.description import ContactSpec
from hzd_cli.model.robot.robot import Robot

#: Central-difference step for coordinates, velocities and accelerations of order one: it balances
#: the truncation error STEP^2 |f'''| / 6 against the rounding error 1e-16 |f| / STEP.
STEP = 1e-5
#: Largest accepted relative error of an exact derivative against central differences.
TOLERANCE = 1e-6

#: Robots of the checks: the kneed biped of Ames's subject S1, AMBER2 (point and, in the
#: variant, flat contacts), ATRIAS (8 closures, 4 damped springs) and Bolt.
ROBOT_NAMES = ("kneed_biped", "amber2", "amber2_flat", "atrias", "bolt")


def central_difference(f: Callable[[np.ndarray], np.ndarray], x: np.ndarray, h: float = STEP) -> np.ndarray:
    """df/dx by central differences: shape f(x).shape + (x.size,)."""
    columns = []
    for i in range(x.size):
        e = np.zeros(x.size)
        e[i] = h
        columns.append((np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2.0 * h))
    return np.stack(columns, axis=-1)


#: Norm below which a derivative counts as zero: there the error is taken relative to this floor,
#: since central differences of a derivative that vanishes return their rounding noise
#: (about 1e-16 |f| / STEP, i.e. 1e-9 for |f| of ten).
FLOOR = 1e-2


def relative_error(exact: np.ndarray, approx: np.ndarray, floor: float = FLOOR) -> float:
    """|exact - approx| / max(|approx|, floor), Frobenius norms."""
    error = np.linalg.norm(np.asarray(exact) - np.asarray(approx))
    return float(error / max(np.linalg.norm(approx), floor))


def check(label: str, exact: np.ndarray, approx: np.ndarray, tolerance: float = TOLERANCE,
          floor: float = FLOOR) -> float:
    """Assert that exact and approx agree to ``tolerance`` (relative_error) and print the error."""
    error = relative_error(exact, approx, floor)
    print(f"FD {label} {error:.2e} (|fd| {np.linalg.norm(approx):.1e})")
    assert error < tolerance, f"{label}: relative error {error:.3e}"
    return error


@lru_cache(maxsize=None)
def robot_named(name: str) -> Robot:
    """A robot of ROBOT_NAMES, built once per test process."""
    if name == "kneed_biped":
        return load_robot("kneed_biped", published_parameters("ames_s1", "winter"))
    if name == "amber2_flat":
        return flat_footed(load_robot("amber2"))
    return load_robot(name)


def flat_footed(robot: Robot) -> Robot:
    """AMBER2 with two more contacts: each toe held flat (world x, z and pitch)."""
    contacts = {**robot.description.contacts,
                "stance_toe_flat": ContactSpec("stance_toe", "flat", 0.8),
                "swing_toe_flat": ContactSpec("swing_toe", "flat", 0.8)}
    return Robot(dataclasses.replace(robot.description, contacts=contacts), robot.urdf_text)


def contact_sets(name: str) -> list[tuple[str, ...]]:
    """The contact sets of a robot's domains (the flat variant: a flat stance toe and a point swing heel)."""
    if name == "amber2_flat":
        return [("stance_toe_flat",), ("stance_toe_flat", "swing_heel"), ("stance_toe_flat", "swing_toe_flat")]
    robot = robot_named(name)
    sets = {d.contacts for domains in robot.description.hybrid.values() for d in domains}
    return sorted(sets)


def random_state(robot: Robot, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, v, a): the guard seed perturbed by 0.15 rad, v ~ N(0, 1), a ~ N(0, 3^2).

    Near the guard seed every segment has its nominal shape, so the atan2 pitches and the
    leg slope m_nsl are well conditioned.
    """
    rng = np.random.default_rng(seed)
    q = robot.configuration(robot.description.guard_seed) + 0.15 * rng.standard_normal(robot.nq)
    return q, rng.standard_normal(robot.nv), 3.0 * rng.standard_normal(robot.nv)
