"""Partial hybrid zero dynamics: the surfaces PZ_v and what lives on them (Ames Sect. 5, Zhao Sect. V).

* :mod:`~hzd_cli.model.zero_dynamics.surface_point` – states on PZ_v, Zhao (41)-(43), (60)-(61);
* :mod:`~hzd_cli.model.zero_dynamics.phzd` – Theorem 1's constraints (C1)-(C3) in closed form, Ames (23)-(26);
* :mod:`~hzd_cli.model.zero_dynamics.hybrid_zero_dynamics` – one-degree under-actuation in closed form;
* :mod:`~hzd_cli.model.zero_dynamics.reconstruction` – the PHZD reconstruction of a step, Zhao (43), (53).
"""
