"""Joint PD tracking of an exported trajectory, state-based through tau, Zhao (54)-(55).

u = u_ff(tau) - K_p B^T (q - q_d(tau)) - K_d B^T (v - v_d(tau)), where B^T maps the state to
the actuated coordinates (joint angles, or relative pitches such as Ames's stance-ankle
angle: for planar chains B^T q is exactly that angle up to a constant), and the desired
values are read at the robot's own phase tau(q) (Zhao Sect. VI-A: time is replaced by the
state-based tau). With ``feedforward`` off this is Zhao's pure PD law (54).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.control.human_inspired import OutputState
from hzd_cli.model.control.joint_trajectory import JointTrajectory
from hzd_cli.model.dynamics.contact_dynamics import AffineDynamics
from hzd_cli.model.robot.kinematics import RobotKinematics


class PDTracking:
    """The PD law (54) for one domain.

    Args:
        trajectory: Desired states over the step (by tau).
        B: Actuation matrix of the domain (nv, m).
        kp: Proportional gain [N m/rad] (scalar or (m,)).
        kd: Derivative gain [N m s/rad] (scalar or (m,)).
        feedforward: Add the nominal gait's torques u_ff(tau).
    """

    def __init__(self, trajectory: JointTrajectory, B: np.ndarray, kp, kd, feedforward: bool = True) -> None:
        self.trajectory = trajectory
        self.Bt = B.T
        self.kp = np.broadcast_to(np.asarray(kp, dtype=float), (B.shape[1],))
        self.kd = np.broadcast_to(np.asarray(kd, dtype=float), (B.shape[1],))
        self.feedforward = feedforward

    def errors(self, kin: RobotKinematics, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """Tracking errors of the actuated coordinates: position (m,) [rad], velocity (m,) [rad/s]."""
        q_d, v_d, _ = self.trajectory.at_tau(tau)
        return self.Bt @ (kin.q - q_d), self.Bt @ (kin.v - v_d)

    def control(self, state: OutputState, dyn: AffineDynamics, kin: RobotKinematics, check: bool = False) -> np.ndarray:
        e, de = self.errors(kin, state.tau.value)
        u = -self.kp * e - self.kd * de
        if self.feedforward:
            u = u + self.trajectory.at_tau(state.tau.value)[2]
        return u
