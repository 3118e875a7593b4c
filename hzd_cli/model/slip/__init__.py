"""Bipedal spring-mass (SLIP) walking, Zhao Sect. II-B eq. (1), Fig. 5: ATRIAS's reference gait.

* :mod:`~hzd_cli.model.slip.spring_mass` – the model, its phases, gaits, return map and CoM path.
"""
