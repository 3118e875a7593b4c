"""Bipedal spring-mass (SLIP) walking, ATRIAS's reference: Zhao Sect. II-B eq. (1), Fig. 5; Geyer et al. 2006.

Modules, each using only those listed before it:

* :mod:`~hzd_cli.model.slip.model` – the point mass on two spring legs: parameters, the
  vector field of Zhao (1), the energy;
* :mod:`~hzd_cli.model.slip.domains` – single and double support, touch-down and lift-off,
  the integration of one domain to its event;
* :mod:`~hzd_cli.model.slip.return_map` – the Poincare map at vertical leg orientation
  (VLO) and the symmetric gaits' VLO heights;
* :mod:`~hzd_cli.model.slip.gait` – a periodic gait, its 2 x 2 Jacobian and eigenvalues;
  the gaits at an energy or a speed;
* :mod:`~hzd_cli.model.slip.perturbation` – a perturbed walk against the linearization;
* :mod:`~hzd_cli.model.slip.com_trajectory` – the centre-of-mass path of one step, the
  target of the SLIP-inspired optimization of ATRIAS.
"""
