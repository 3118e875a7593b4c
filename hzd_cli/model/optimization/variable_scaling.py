"""A SparseNLP in scaled variables x = D z, D diagonal: the same problem, better posed for IPOPT.

IPOPT scales the objective and the constraint rows (``nlp_scaling_method``) but not the
variables, and its L-BFGS Hessian starts as a multiple of the identity in them. Where the
variables differ in scale by orders of magnitude (walking-function amplitudes [rad] beside
frequencies [rad/s] and decay rates [1/s]) the first quasi-Newton steps are then far too long in
some and too short in others. With D = diag(1 / sqrt(H_ii)) for an estimate H of the objective's
Hessian, the identity in z is H's diagonal in x (Jacobi preconditioning).
"""

from __future__ import annotations

import numpy as np

from hzd_cli.model.optimization.sparse_nlp import SparseNLP


class ScaledVariables:
    """``nlp`` in the variables z = x / scale; implements SparseNLP.

    Args:
        nlp: The problem in x (n,).
        scale: D, positive (n,) in x's units per unit of z.
    """

    def __init__(self, nlp: SparseNLP, scale: np.ndarray) -> None:
        self.nlp = nlp
        self.scale = np.asarray(scale, dtype=float)
        if self.scale.shape != (nlp.n,) or not np.all(self.scale > 0):
            raise ValueError(f"the variable scale must be positive of shape ({nlp.n},)")
        self.n, self.m = nlp.n, nlp.m
        self.x0 = np.asarray(nlp.x0, dtype=float) / self.scale
        self.lbx, self.ubx = np.asarray(nlp.lbx) / self.scale, np.asarray(nlp.ubx) / self.scale
        self.lbg, self.ubg = nlp.lbg, nlp.ubg
        self._cols = np.asarray(nlp.jacobian_structure()[1], dtype=np.int64)

    def x_of(self, z: np.ndarray) -> np.ndarray:
        """The unscaled variables x = D z (n,)."""
        return np.asarray(z, dtype=float) * self.scale

    def objective(self, z: np.ndarray) -> float:
        return self.nlp.objective(self.x_of(z))

    def gradient(self, z: np.ndarray) -> np.ndarray:
        """df/dz = D df/dx (n,)."""
        return np.asarray(self.nlp.gradient(self.x_of(z))) * self.scale

    def constraints(self, z: np.ndarray) -> np.ndarray:
        return self.nlp.constraints(self.x_of(z))

    def jacobian_structure(self) -> tuple[np.ndarray, np.ndarray]:
        return self.nlp.jacobian_structure()

    def jacobian_values(self, z: np.ndarray) -> np.ndarray:
        """dg/dz = (dg/dx) D, entry by entry in the pattern's order (nnz,)."""
        return np.asarray(self.nlp.jacobian_values(self.x_of(z))) * self.scale[self._cols]
