"""A planar biped from URDF plus robot YAML, through Pinocchio.

* :mod:`~hzd_cli.model.robot.description` – the checked robot YAML (contacts, actuators, springs, cycles);
* :mod:`~hzd_cli.model.robot.robot` – the Pinocchio model, actuation, relabelling, springs, closures;
* :mod:`~hzd_cli.model.robot.kinematics` – points, pitches and the centre of mass as jets at a state;
* :mod:`~hzd_cli.model.robot.motion_kinematics` – the same as Taylor jets along a motion (q, v, a), and contact terms;
* :mod:`~hzd_cli.model.robot.segment_pitches` – segment and foot pitches from their two points, shared by both;
* :mod:`~hzd_cli.model.robot.derivative_model` – the Pinocchio model rebuilt for the analytical derivatives;
* :mod:`~hzd_cli.model.robot.kneed_biped` – the URDF of Ames's kneed biped from anthropometrics.
"""
