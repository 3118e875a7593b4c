"""A planar biped from URDF plus robot YAML, through Pinocchio.

* :mod:`~hzd_cli.model.robot.description` – the checked robot YAML (contacts, actuators, springs, cycles);
* :mod:`~hzd_cli.model.robot.robot` – the Pinocchio model, actuation, relabelling, springs, closures;
* :mod:`~hzd_cli.model.robot.kinematics` – points, pitches and the centre of mass as jets at a state;
* :mod:`~hzd_cli.model.robot.kneed_biped` – the URDF of Ames's kneed biped from anthropometrics.
"""
