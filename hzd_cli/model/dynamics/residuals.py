"""Residuals of the equations of motion and of the impact, with exact first derivatives.

Direct collocation imposes the constrained dynamics, Zhao (12) (Ames (1)), as a defect at
every node,
    r = M(q) a + h(q, v) - tau_passive(q, v) - B u - Jc(q)^T lam = 0   (nv,),
and the plastic impact, Ames (4) / Zhao (18), as
    r = M(q) (v+ - v-) - Jc(q)^T Lambda = 0   (nv,),
with lam, Lambda stacked like :func:`hzd_cli.model.dynamics.contact_dynamics.contact_constraints`
(loop closures, then the contacts' world x, z[, pitch] rows).

Where the derivatives come from (all on the chain-base model,
:mod:`hzd_cli.model.robot.derivative_model`):

* M a + h and d/dq, d/dv, d/da = M: ``computeRNEADerivatives``;
* d(M(q) w)/dq: ``computeRNEADerivatives`` at (q, 0, w), which differentiates
  M(q) w + g(q), minus ``computeGeneralizedGravityDerivatives``;
* d(Jc(q)^T lam)/dq = sum_k lam_k dJ_k/dq: the kinematic Hessians
  (``computeJointKinematicHessians``, ``getFrameKinematicHessian`` in LOCAL_WORLD_ALIGNED);
  the closure rows are constant. The Python binding hands the (6, nv, nv) Hessian tensor
  over with C strides on Eigen's column-major buffer: read in Fortran order it is
  H[i, j, l] = dJ[i, j]/dq_l (:func:`frame_hessian`);
* tau_passive (springs and dampers, :meth:`hzd_cli.model.robot.robot.Robot.passive_forces`) is
  linear in (q, v); its constant Jacobians are its values at unit vectors.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from hzd_cli.model.robot.derivative_model import (
    DerivativeModel,
    derivative_model,
    frame_hessian,
)
from hzd_cli.model.robot.motion_kinematics import contact_components

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass(frozen=True)
class DynamicsResidual:
    """r (nv,) [N, N m] of the equations of motion and its derivatives (nv, .)."""

    r: np.ndarray
    dr_dq: np.ndarray
    dr_dv: np.ndarray
    dr_da: np.ndarray
    dr_du: np.ndarray
    dr_dlam: np.ndarray


@dataclass(frozen=True)
class ImpactResidual:
    """r (nv,) [N s, N m s] of the impact equation and its derivatives (nv, .)."""

    r: np.ndarray
    dr_dq: np.ndarray
    dr_dv_minus: np.ndarray
    dr_dv_plus: np.ndarray
    dr_dimpulse: np.ndarray


def dynamics_residual(robot, q: np.ndarray, v: np.ndarray, a: np.ndarray, u: np.ndarray, lam: np.ndarray,
                      contacts: tuple[str, ...], B: np.ndarray) -> DynamicsResidual:
    """Zhao (12): r = M a + h - tau_passive - B u - Jc^T lam and its derivatives.

    Args:
        robot: The robot.
        q, v, a: Configuration (nq,), velocity (nv,), acceleration (nv,).
        u: Inputs (m,) [N m]; B: actuation matrix (nv, m).
        lam: Constraint wrench (k,) [N, N m], closures then ``contacts``.
        contacts: Active contact roles.
    """
    dm = derivative_model(robot)
    dtau_dq, dtau_dv, M = (np.array(x) for x in pin.computeRNEADerivatives(dm.model, dm.dynamics_data, q, v, a))
    tau = pin.rnea(dm.model, dm.dynamics_data, q, v, a)
    P_q, P_v = passive_jacobians(robot)
    Jc, dJtlam_dq = constraint_jacobian_and_hessian(robot, dm, q, contacts, lam)
    r = tau - P_q @ q - P_v @ v - B @ u - Jc.T @ lam
    return DynamicsResidual(r, dtau_dq - P_q - dJtlam_dq, dtau_dv - P_v, _symmetric(M), -B, -Jc.T)


def impact_residual(robot, q: np.ndarray, v_minus: np.ndarray, v_plus: np.ndarray, impulse: np.ndarray,
                    contacts: tuple[str, ...]) -> ImpactResidual:
    """Ames (4) / Zhao (18): r = M(q) (v+ - v-) - Jc(q)^T impulse and its derivatives.

    Args:
        q: Configuration at impact (nq,); v_minus, v_plus: velocities before and after (nv,).
        impulse: Contact impulse (k,) [N s], closures then ``contacts``.
        contacts: The contacts held after the impact.
    """
    dm = derivative_model(robot)
    w = v_plus - v_minus
    dtau_dq, _, M = (np.array(x) for x in pin.computeRNEADerivatives(dm.model, dm.dynamics_data, q,
                                                                    np.zeros(robot.nv), w))
    dg_dq = pin.computeGeneralizedGravityDerivatives(dm.model, dm.dynamics_data, q)
    M = _symmetric(M)
    Jc, dJtimp_dq = constraint_jacobian_and_hessian(robot, dm, q, contacts, impulse)
    return ImpactResidual(M @ w - Jc.T @ impulse, dtau_dq - dg_dq - dJtimp_dq, -M, M, -Jc.T)


def constraint_jacobian_and_hessian(robot, dm: DerivativeModel, q: np.ndarray, contacts: tuple[str, ...],
                                    lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Jc (k, nv) stacked like contact_constraints and d(Jc^T lam)/dq (nv, nv)."""
    model, data = dm.model, dm.hessian_data
    C = robot.closure_matrix
    blocks, dJtlam_dq, start = [C], np.zeros((robot.nv, robot.nv)), C.shape[0]
    if contacts:
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        pin.computeJointKinematicHessians(model, data, q)
    for role in contacts:
        point, rows, signs = contact_components(robot, role)
        fid = dm.frames[point]
        J = pin.getFrameJacobian(model, data, fid, _LWA)[rows] * signs[:, None]
        weights = signs * lam[start:start + len(rows)]
        dJtlam_dq += np.tensordot(weights, frame_hessian(model, data, fid)[rows], axes=1)
        blocks.append(J)
        start += len(rows)
    return np.vstack(blocks), dJtlam_dq


_PASSIVE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def passive_jacobians(robot) -> tuple[np.ndarray, np.ndarray]:
    """d tau_passive/dq and d tau_passive/dv (nv, nv) [N m/rad, N m s/rad], constant.

    Robot.passive_forces is linear in (q, v) without offset, so its columns are its values
    at unit vectors (zero matrices for a robot without springs). Cached per robot.
    """
    found = _PASSIVE.get(robot)
    if found is None:
        eye, zero = np.eye(robot.nv), np.zeros(robot.nv)
        if robot.passive_forces(zero, zero) is None:
            found = (np.zeros((robot.nv, robot.nv)), np.zeros((robot.nv, robot.nv)))
        else:
            found = (np.column_stack([robot.passive_forces(e, zero) for e in eye]),
                     np.column_stack([robot.passive_forces(zero, e) for e in eye]))
        _PASSIVE[robot] = found
    return found


def _symmetric(M: np.ndarray) -> np.ndarray:
    """M from its upper triangle (Pinocchio's algorithms guarantee that one only)."""
    return np.triu(M) + np.triu(M, 1).T
