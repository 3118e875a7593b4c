"""The closed-loop hybrid system H^(alpha, eps) (Ames (19), Zhao (3)) and its simulation.

* :mod:`~hzd_cli.model.simulation.closed_loop` – one controller per domain: the vector fields;
* :mod:`~hzd_cli.model.simulation.simulator` – event-driven integration with impacts and checks.
"""
