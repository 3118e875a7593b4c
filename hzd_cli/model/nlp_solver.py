"""Sparse NLPs and their solver: the one import for code that poses and solves one.

* :class:`SparseNLP`, :class:`NLPResult` (:mod:`hzd_cli.model.sparse_nlp`): the problem
  protocol and what a solve returns;
* :func:`solve`, :class:`IpoptOptions` (:mod:`hzd_cli.model.ipopt_solver`): IPOPT through casadi;
* :func:`check_derivatives` (:mod:`hzd_cli.model.derivative_check`): the problem's first
  derivatives against central differences.
"""

from hzd_cli.model.derivative_check import DerivativeError, check_derivatives
from hzd_cli.model.ipopt_solver import BUNDLED_LINEAR_SOLVERS, IpoptOptions, solve
from hzd_cli.model.sparse_nlp import NLPResult, SparseNLP

__all__ = ["BUNDLED_LINEAR_SOLVERS", "DerivativeError", "IpoptOptions", "NLPResult", "SparseNLP",
           "check_derivatives", "solve"]
