"""Human walking data as the reference of a gait (Ames (11), Jiang (9), Zhao (57)).

The cost is the weighted least-squares distance of the gait's walking functions from the
subject's human outputs over the human step's time. A robot of another size (bolt, a smaller
AMBER2) is fitted to the human's motion at the same Froude number (dynamic similarity,
Alexander and Jayes 1983): with s the robot's leg length over the subject's, the hip position
(the velocity-modulating output) is scaled by s and the step's time by sqrt(s), so the angles
keep their human shape and the speed is sqrt(s) times the human's. For the kneed biped built
from the subject s is one.

The start from nothing reconstructs the step from the fitted walking functions
(:func:`~hzd_cli.model.optimization.collocation.initial_guess.from_walking_functions`) with
the domains' durations from the human step's events (foot flat, heel lift).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hzd_cli.human.subject import Subject
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation.costs import human_data_cost
from hzd_cli.model.optimization.collocation.initial_guess import Guess, from_walking_functions
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.outputs.gait import Gait
from hzd_cli.model.outputs.human_fit import fitted_gait
from hzd_cli.model.outputs.human_kinematics import HumanKinematics
from hzd_cli.model.outputs.human_outputs import HumanOutputs

#: The human event that ends a domain with this guard (subject file ``events``, docs/formats.md).
GUARD_EVENTS = {("height", "stance_toe"): "stance_foot_flat", ("normal_force", "stance_heel"): "stance_heel_lift",
                ("normal_force", "swing_toe"): "swing_toe_off", ("normal_force", "swing_foot"): "swing_toe_off"}


@dataclass
class HumanReference:
    """A subject's step as the reference.

    Attributes:
        subject: The subject file's data.
        names: The velocity-modulating output, then the position outputs.
        function: Walking function of the position outputs (``cwf``: Ames, ``ecwf``: Zhao (26)).
        scale: Robot leg length over the subject's, s (the hip position's unit; time's is sqrt(s)).
        data: The human outputs the cost compares with (hip position and time scaled).
    """

    subject: Subject
    names: tuple[str, ...]
    function: str
    scale: float
    data: HumanOutputs
    cost_label: str = "human-data cost (Zhao (57), Ames (11))"

    @classmethod
    def of(cls, subject: Subject, names: tuple[str, ...], function: str, robot) -> "HumanReference":
        """The reference for a robot: the subject's outputs at the robot's size (module docstring)."""
        scale = (robot.lengths["thigh"] + robot.lengths["shank"]) / (subject.thigh_length + subject.calf_length)
        data = HumanOutputs.of_subject(subject, names)
        data.y[names[0]] = data.y[names[0]] * scale
        data.t = data.t * np.sqrt(scale)
        return cls(subject, names, function, scale, data)

    def cost(self, problem, z: np.ndarray) -> tuple[float, np.ndarray]:
        return human_data_cost(self.data)(problem, z)

    def template(self, system: HybridSystem) -> Gait:
        """The fit of every output's walking function (Ames (12)), per-domain outputs from the cycle."""
        return system.gait_for(fitted_gait(self.data, self.names, self.function))

    def hip_offset(self) -> float:
        """The human's velocity-modulating output at heel strike, in the robot's size [m]: p0 of the start."""
        return float(np.asarray(output(self.names[0])(HumanKinematics.of_subject(self.subject)))[0]) * self.scale

    def durations(self, system: HybridSystem) -> list[float]:
        """Each domain's share of the human step [s]: up to its guard's human event, the last to the end."""
        events = (self.subject.metadata or {}).get("events", {})
        ends = []
        for k, domain in enumerate(system.domains[:-1]):
            event = events.get(GUARD_EVENTS.get(domain.spec.guard, ""), {})
            ends.append(float(event.get("mean_fraction", (k + 1) / len(system))))
        ends = np.clip(np.array(ends + [1.0]), 0.0, 1.0)
        shares = np.diff(np.concatenate([[0.0], np.maximum.accumulate(ends)]))
        return list(np.maximum(shares, 0.02) * self.data.duration)

    def scratch(self, system: HybridSystem, template: Gait, fractions: list[np.ndarray]) -> Guess:
        robot = system.robot
        q_start = robot.relabel @ robot.configuration(robot.description.guard_seed)
        return from_walking_functions(system, template, self.hip_offset(), self.durations(system), fractions, q_start)
