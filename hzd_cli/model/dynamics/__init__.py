"""The hybrid control system of a gait, Zhao (2)-(18), before any controller.

* :mod:`~hzd_cli.model.dynamics.contact_dynamics` – constrained dynamics, affine in the input, (12)-(14);
* :mod:`~hzd_cli.model.dynamics.impact` – the plastic impact map, Ames (4) / Zhao (18);
* :mod:`~hzd_cli.model.dynamics.hybrid_system` – the domain cycle: contacts, actuation, guards, resets;
* :mod:`~hzd_cli.model.dynamics.residuals` – residuals of the equations of motion and the impact, with exact first derivatives.
"""
