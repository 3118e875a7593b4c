"""Stability of a gait: the Poincare return map, its fixed point and eigenvalues (Ames Sect. 2, Zhao (44)-(50)).

* :mod:`~hzd_cli.model.stability.poincare` – charts of the guard, Newton's fixed point, the Jacobian.
"""
