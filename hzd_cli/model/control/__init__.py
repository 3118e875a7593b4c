"""Controllers of a domain: what the robot does with its inputs.

* :mod:`~hzd_cli.model.control.human_inspired` – IO linearization of the outputs, Ames (17), Zhao (32)/(34);
* :mod:`~hzd_cli.model.control.joint_trajectory` – desired joint states of a step by phase (Zhao Sect. VI);
* :mod:`~hzd_cli.model.control.pd_tracking` – joint PD tracking of that trajectory, Zhao (54)-(55).
"""
