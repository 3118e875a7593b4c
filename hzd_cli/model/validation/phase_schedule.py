"""The exported step as a function of the phase tau: which domain's part, and its desired values.

A joint-level controller reads the exported trajectory at the robot's own phase tau(q)
(Zhao Sect. VI-A). A multi-domain trajectory has one part per domain; the part is chosen
by the phase alone (the domain whose first sample's tau the phase has reached), since an
engine with soft contacts has no crisp contact events to switch on.
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.control.joint_trajectory import JointTrajectory


class PhaseSchedule:
    """Desired q, v and feed-forward u of a step by tau.

    Args:
        trajectory: The exported step (one or several domains, canonical labelling).
    """

    def __init__(self, trajectory: JointTrajectory) -> None:
        count = 1 if trajectory.domain is None else len(trajectory.domain_names)
        self.parts = [trajectory.of_domain(i) for i in range(count)]
        self.starts = np.array([part.tau[0] for part in self.parts])
        self.tau_end = float(trajectory.tau[-1])
        self.tau_mid = 0.5 * (float(trajectory.tau[0]) + self.tau_end)

    def domain(self, tau: float) -> int:
        """Index of the part whose phase range tau [s] has reached (the first before any)."""
        return max(int(np.searchsorted(self.starts, tau, side="right")) - 1, 0)

    def at(self, tau: float) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
        """(domain, q_d (nq,), v_d (nv,), u_ff (m,)) at phase tau [s], extended beyond the ends."""
        i = self.domain(tau)
        q, v, u = self.parts[i].at_tau(tau)
        return i, q, v, u
