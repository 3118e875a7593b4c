"""The mathematics of hzd: no files, no printing (progress by ``logging``).

Packages, each using only those listed after it (an import-linter contract holds this):

* :mod:`~hzd_cli.model.optimization` – gait design problems and their solvers, and
  :mod:`~hzd_cli.model.validation` – the replay in an independent engine (MuJoCo), beside it;
* :mod:`~hzd_cli.model.slip` – the bipedal spring-mass (SLIP) walking model, ATRIAS's reference;
* :mod:`~hzd_cli.model.stability` – Poincare return map, fixed point, eigenvalues;
* :mod:`~hzd_cli.model.zero_dynamics` – partial hybrid zero dynamics: surface points, Theorem 1's
  constraints, closed-form zero dynamics, the PHZD reconstruction;
* :mod:`~hzd_cli.model.simulation` – the closed-loop hybrid system and its event-driven simulation;
* :mod:`~hzd_cli.model.control` – the human-inspired controller, PD tracking, output transients;
* :mod:`~hzd_cli.model.dynamics` – constrained dynamics, plastic impacts, the domain cycle;
* :mod:`~hzd_cli.model.robot` – the robot description, its Pinocchio model and kinematics;
* :mod:`~hzd_cli.model.outputs` – jets, output definitions, walking functions, gaits, human outputs.
"""
