"""Outputs of walking: one definition each, evaluated on the human and on the robot.

An output is a function of a :class:`Kinematics` source, which provides segment
pitches, point positions and segment lengths in the stance/swing labelling:

* on human data (:class:`hzd_cli.model.outputs.human_kinematics.HumanKinematics`) pitches
  and points are arrays over the samples of a step and outputs evaluate to arrays;
* on a robot state (:class:`hzd_cli.model.robot.kinematics.RobotKinematics`) they are
  :class:`~hzd_cli.model.outputs.jet.Jet` objects built from Pinocchio, and outputs evaluate to
  jets (value, Jacobian, rate and drift), which is what the controller and the PHZD
  constraints need.

Sign conventions are Ames 2011's (Fig. 1, relabeling (8)): every pitch is a
counter-clockwise rotation in the sagittal plane (x forward, z up); leg segments are
measured from the downward vertical (positive when the lower end lies ahead of the
upper end), feet from the forward horizontal (toe up positive). Jiang et al. measure
theta_hip the other way round (their theta_hip = -ours).

Segments: ``stance_shank``, ``stance_thigh``, ``swing_thigh``, ``swing_shank``,
``stance_foot``, ``swing_foot``. Points: ``hip``, ``stance_ankle``, ``swing_ankle``
(plus ``stance_knee``, ``swing_knee``). Lengths: ``thigh`` (L_t), ``shank`` (L_c), in [m].
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, Union

import numpy as np

from hzd_cli.model.outputs.jet import Jet

Value = Union[Jet, np.ndarray, float]


class Kinematics(Protocol):
    """What an output may ask of the body it is evaluated on."""

    def pitch(self, segment: str) -> Value:
        """Pitch of a segment in [rad] (see module docstring)."""

    def point(self, name: str) -> tuple[Value, Value]:
        """(x, z) of a point relative to the stance ankle, in [m]."""

    def length(self, segment: str) -> float:
        """Length of a segment (``thigh``, ``shank``) in [m]."""


@dataclass(frozen=True)
class Output:
    """One output of walking.

    Attributes:
        name: Key in configs and artifacts.
        label: Name as in the papers (for tables and figures).
        unit: Unit of its value.
        description: One line (with the paper equation it comes from).
        velocity_modulating: True for the outputs whose rate is the relative degree one
            output y1 and which parametrize time tau (Ames (13), (15); Jiang (4), (6)).
        evaluate: The definition, a function of a :class:`Kinematics`.
    """

    name: str
    label: str
    unit: str
    description: str
    velocity_modulating: bool
    evaluate: Callable[[Kinematics], Any]

    def __call__(self, kin: Kinematics) -> Any:
        return self.evaluate(kin)


def _p_hip(k: Kinematics) -> Value:
    hip_x, _ = k.point("hip")
    ankle_x, _ = k.point("stance_ankle")
    return hip_x - ankle_x


def _p_hip_lin(k: Kinematics) -> Value:
    return -k.length("shank") * k.pitch("stance_shank") - k.length("thigh") * k.pitch("stance_thigh")


def _m_nsl(k: Kinematics) -> Value:
    hip_x, hip_z = k.point("hip")
    ankle_x, ankle_z = k.point("swing_ankle")
    return (ankle_x - hip_x) / (ankle_z - hip_z)


def _m_nsl_lin(k: Kinematics) -> Value:
    lt, lc = k.length("thigh"), k.length("shank")
    return -(lt * k.pitch("swing_thigh") + lc * k.pitch("swing_shank")) / (lt + lc)


OUTPUTS: dict[str, Output] = {o.name: o for o in (
    Output("p_hip", "p_hip", "m", "forward hip position over the stance ankle (Ames Sect. 3; Jiang (1))",
           True, _p_hip),
    Output("p_hip_lin", "dp_hip", "m", "linearized hip position -L_c theta_sf - L_t (theta_sf + theta_sk) "
           "(Jiang (2); Zhao (41))", True, _p_hip_lin),
    Output("m_nsl", "m_nsl", "1", "slope of the non-stance leg, ankle relative to hip, dx/dz (Ames Sect. 3; "
           "Jiang (3))", False, _m_nsl),
    Output("m_nsl_lin", "dm_nsl", "1", "linearized non-stance leg slope (Jiang (4), hip angle converted to "
           "Ames's sign)", False, _m_nsl_lin),
    Output("theta_hip", "theta_hip", "rad", "hip angle: stance thigh minus swing thigh pitch (Ames Fig. 1)",
           False, lambda k: k.pitch("stance_thigh") - k.pitch("swing_thigh")),
    Output("theta_sk", "theta_sk", "rad", "stance knee: stance thigh minus stance shank pitch (Ames Fig. 1)",
           False, lambda k: k.pitch("stance_thigh") - k.pitch("stance_shank")),
    Output("theta_nsk", "theta_nsk", "rad", "non-stance knee: swing thigh minus swing shank pitch (Ames "
           "Fig. 1)", False, lambda k: k.pitch("swing_thigh") - k.pitch("swing_shank")),
    Output("theta_sf", "theta_sf", "rad", "stance shank pitch from the vertical (Ames's theta_sf)",
           False, lambda k: k.pitch("stance_shank")),
    Output("theta_nsf", "theta_nsf", "rad", "non-stance foot pitch above the horizontal (Zhao Ex. 9)",
           False, lambda k: k.pitch("swing_foot")),
    Output("theta_sa", "theta_sa", "rad", "stance ankle: stance foot pitch minus stance shank pitch, dorsiflexion "
           "positive (Zhao Ex. 9)", False, lambda k: k.pitch("stance_foot") - k.pitch("stance_shank")),
    Output("theta_tor", "theta_tor", "rad", "torso pitch from the upward vertical, leaning back positive (Zhao Ex. 9;"
           " needs a torso segment, so robots only: the shipped human data have no trunk markers)",
           False, lambda k: k.pitch("torso")),
)}

#: Jiang et al.'s seven candidate outputs (Sect. II), in their order.
JIANG_CANDIDATES = ("p_hip", "p_hip_lin", "m_nsl", "m_nsl_lin", "theta_hip", "theta_sk", "theta_nsk")

#: The six output combinations of Jiang Table III: (velocity-modulating, hip, sk, nsk).
COMBINATIONS: dict[str, tuple[str, str, str, str]] = {
    "Y1": ("p_hip", "m_nsl", "theta_sk", "theta_nsk"),
    "Y2": ("p_hip", "m_nsl_lin", "theta_sk", "theta_nsk"),
    "Y3": ("p_hip", "theta_hip", "theta_sk", "theta_nsk"),
    "Y4": ("p_hip_lin", "m_nsl", "theta_sk", "theta_nsk"),
    "Y5": ("p_hip_lin", "m_nsl_lin", "theta_sk", "theta_nsk"),
    "Y6": ("p_hip_lin", "theta_hip", "theta_sk", "theta_nsk"),
}


#: Outputs a robot YAML declares (``outputs:``, linear in its joint coordinates, Zhao (25)); each
#: evaluates through the kinematics' ``joint_output``, so two robots may share a name.
DECLARED: dict[str, Output] = {}


def declare_robot_outputs(names) -> None:
    """Make a robot's declared outputs known by name (called when the robot is built)."""
    for name in names:
        DECLARED.setdefault(name, Output(name, name, "rad", "declared by the robot YAML: a linear combination of "
                                         "joint coordinates (Zhao (25))", False,
                                         lambda k, _n=name: k.joint_output(_n)))


def output(name: str) -> Output:
    """Look up an output by name; KeyError lists the known names."""
    found = OUTPUTS.get(name) or DECLARED.get(name)
    if found is None:
        raise KeyError(f"unknown output {name!r}; known outputs: {', '.join([*OUTPUTS, *DECLARED])}")
    return found


def parse_output_selection(text: str) -> tuple[str, ...]:
    """Output names from ``all`` (Jiang's seven), ``Y1``..``Y6`` or ``a,b,c``.

    Raises:
        KeyError: an unknown combination or output name.
    """
    key = text.strip()
    if key == "all":
        return JIANG_CANDIDATES
    if key.upper() in COMBINATIONS:
        return COMBINATIONS[key.upper()]
    names = tuple(n.strip() for n in key.split(",") if n.strip())
    for n in names:
        output(n)
    if not names:
        raise KeyError("empty output selection")
    return names
