"""Joint trajectories of a gait for a joint-level controller, Zhao Sect. VI.

On the partial zero dynamics surface the full state is a function of the hip coordinates
(xi1, xi2) = (y_sa, d y_sa/dt), Zhao (41); the PHZD reconstruction (43) gives
theta = Psi(xi1) (here by Newton, so nonlinear outputs work too) and
theta_dot = Phi(xi1, xi2). In a fully actuated domain the controller shapes the hip
velocity as xi2_dot = -k1 (xi2 - v_hip), whose closed-form solution (53),

    xi1(t) = v t + (1 - exp(-k1 t)) / k1 (v0 - v) + xi1_0,   xi2(t) = v + exp(-k1 t)(v0 - v),

spares a controller the hip-velocity estimate (k1 = the gain of the relative degree one
row, 2 eps in Ames (17), eps in Zhao (32)). In an under-actuated domain the zero dynamics
have no closed form and are integrated (the closed loop started on Z stays on it).
The feed-forward torques are the controller's inputs along the nominal gait.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from hzd_cli.model.control.joint_trajectory import JointTrajectory
from hzd_cli.model.outputs.definitions import output
from hzd_cli.model.robot.kinematics import RobotKinematics
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.model.simulation.simulator import Simulator, Tolerances
from hzd_cli.model.zero_dynamics.phzd import PHZDConstraints


def sample_times(step_time: float, rate: float) -> np.ndarray:
    """ceil(T rate) + 1 equally spaced times from 0 to T (both ends included) [s]."""
    return np.linspace(0.0, step_time, max(2, int(np.ceil(step_time * rate)) + 1))


def hip_evolution(t: np.ndarray, v_star: float, v0: float, xi1_0: float, k1: float) -> tuple[np.ndarray, np.ndarray]:
    """Zhao (53): xi1(t), xi2(t) of xi2_dot = -k1 (xi2 - v_star) from (xi1_0, v0)."""
    decay = np.exp(-k1 * t)
    return v_star * t + (1.0 - decay) / k1 * (v0 - v_star) + xi1_0, v_star + decay * (v0 - v_star)


def reconstruct_step(loop: ClosedLoop, x_minus: np.ndarray, rate: float) -> JointTrajectory:
    """The desired joint trajectory of one step of a single-domain gait from its fixed point."""
    domain = loop.system.domains[0]
    if domain.actuation == "under":
        return integrate_step(loop, x_minus, rate)
    robot, gait, n = loop.robot, loop.gait, loop.n
    constraints = PHZDConstraints(loop.system)
    point = constraints.point(gait)
    q0, v0_state, _ = loop.system.reset(0, x_minus[:n], x_minus[n:])
    xi1_0 = loop.tau_start(np.concatenate([q0, v0_state]))
    v0 = output(gait.velocity_output)(RobotKinematics(robot, q0, v0_state)).rate
    k1 = loop.controllers[0].y1_gain
    tau_of = lambda t: (hip_evolution(np.asarray(t), gait.v_hip, v0, xi1_0, k1)[0] - xi1_0) / gait.v_hip  # noqa
    step_time = brentq(lambda t: float(tau_of(t)) - point.tau_end, 0.0, 10.0 * point.tau_end, xtol=1e-14)
    t = sample_times(step_time, rate)
    xi1, xi2 = hip_evolution(t, gait.v_hip, v0, xi1_0, k1)
    tau = (xi1 - xi1_0) / gait.v_hip
    qs, vs, us, q = [], [], [], q0.copy()
    for tk, speed in zip(tau, xi2):
        q = constraints.configuration_at(gait, float(tk), xi1_0, q)
        v = constraints.zero_dynamics_velocity(q, gait, xi1_0, float(speed))
        qs.append(q)
        vs.append(v)
        us.append(loop.evaluate(0, np.concatenate([q, v]), xi1_0, None).u)
    return JointTrajectory(t, tau, np.array(qs), np.array(vs), np.array(us), list(robot.coordinates),
                           list(domain.actuators), float(step_time), "reconstruction (43)+(53)")


def integrate_step(loop: ClosedLoop, x_minus: np.ndarray, rate: float) -> JointTrajectory:
    """One step of the closed loop from the fixed point, sampled at ``rate`` (the zero dynamics)."""
    sim = Simulator(loop, Tolerances(1e-11, 1e-11), samples_per_second=rate)
    segment = sim.run(x_minus, 1, record=True).segments[0]      # sampled on the dense output, equally spaced
    t, x = segment.t - segment.t[0], segment.x
    step_time = float(t[-1])
    n = loop.n
    evals = [loop.evaluate(0, xk, segment.tau_start, None) for xk in x]
    return JointTrajectory(t, np.array([e.outputs.tau.value for e in evals]), x[:, :n], x[:, n:],
                           np.array([e.u for e in evals]), list(loop.robot.coordinates),
                           list(loop.system.domains[0].actuators), step_time, "integration")


def integrate_cycle(loop: ClosedLoop, x_minus: np.ndarray, rate: float) -> JointTrajectory:
    """One step of a multi-domain gait's closed loop from its state before the major impact, every
    domain sampled at ``rate`` (its designed step is the closed loop's, Zhao Appendix A); every
    domain uses the same actuators."""
    sim = Simulator(loop, Tolerances(1e-11, 1e-11), samples_per_second=rate)
    segments = sim.run(x_minus, 1, record=True).segments
    n, t0 = loop.n, segments[0].t[0]
    evals = [(seg.domain, loop.evaluate(seg.domain, xk, seg.tau_start, None)) for seg in segments for xk in seg.x]
    x = np.concatenate([seg.x for seg in segments])
    t = np.concatenate([seg.t for seg in segments]) - t0
    return JointTrajectory(t, np.array([e.outputs.tau.value for _, e in evals]), x[:, :n], x[:, n:],
                           np.array([e.u for _, e in evals]), list(loop.robot.coordinates),
                           list(loop.system.domains[0].actuators), float(t[-1]), "integration",
                           np.array([i for i, _ in evals]), [d.name for d in loop.system.domains])
