"""The desired joint trajectory of a step, by phase: what a joint-level controller tracks (Zhao Sect. VI)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline


@dataclass
class JointTrajectory:
    """Desired states of one step, sampled in time.

    Attributes:
        t: Time from the start of the step (N,) [s].
        tau: State-based time tau along the step (N,) [s] (the phase variable).
        q, v: Desired configuration and velocity (N, nq), (N, nv).
        u: Feed-forward inputs (N, m) [N m].
        coordinates: Coordinate names (nq,); actuators: actuator names (m,).
        step_time: Duration of the step [s]; method: ``reconstruction (43)+(53)`` or ``integration``.
        domain: Index of each sample's domain in the cycle (N,), for multi-domain gaits, else None;
            domain_names: their names in the cycle's order. At a domain switch both the state before
            and the state after the reset are samples (at the same t).
    """

    t: np.ndarray
    tau: np.ndarray
    q: np.ndarray
    v: np.ndarray
    u: np.ndarray
    coordinates: list[str]
    actuators: list[str]
    step_time: float
    method: str
    domain: np.ndarray | None = None
    domain_names: list[str] = field(default_factory=list)
    _spline: CubicSpline | None = field(default=None, repr=False, compare=False)

    def of_domain(self, i: int) -> "JointTrajectory":
        """The samples of domain i (the whole trajectory for a single-domain gait): a tracking
        controller of that domain reads only its part, so that the spline never crosses a reset."""
        if self.domain is None:
            return self
        keep = self.domain == i
        if np.count_nonzero(keep) < 2:
            raise ValueError(f"the trajectory has fewer than two samples in domain {i}")
        return JointTrajectory(self.t[keep], self.tau[keep], self.q[keep], self.v[keep], self.u[keep],
                               self.coordinates, self.actuators, self.step_time, self.method,
                               self.domain[keep], self.domain_names)

    def at_tau(self, tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, v, u at a phase tau, by cubic splines, extended by their tangents beyond the samples:
        a tracking controller integrated with an adaptive solver needs a smooth reference (linear
        interpolation puts a kink at every sample, which the step-size control must resolve)."""
        if self._spline is None:
            self._spline = CubicSpline(self.tau, np.hstack([self.q, self.v, self.u]), axis=0)
        x = min(max(tau, self.tau[0]), self.tau[-1])
        # beyond the samples, the tangent line of the end (C1): a robot whose guard comes a little
        # later than the nominal one (e.g. a heel whose force vanishes late) keeps a moving reference
        values = self._spline(x) + (tau - x) * self._spline(x, 1)
        n, m = self.q.shape[1], self.u.shape[1]
        return values[:n], values[n:2 * n], values[2 * n:2 * n + m]
