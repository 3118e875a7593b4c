"""The pipeline stages: one function per stage, from its configuration to its artifact.

* :mod:`~hzd_cli.stages.prepare_data` – raw motion capture -> subject file (``prepare-data``);
* :mod:`~hzd_cli.stages.fit` – walking functions fitted to a subject (``fit-human``, Ames (12));
* :mod:`~hzd_cli.stages.optimize` – the gait closest to a reference with (P)HZD (``optimize-phzd``):
  the method by name from the registry :mod:`~hzd_cli.stages.optimize_methods`, one of
  :mod:`~hzd_cli.stages.optimize_theorem1` (Ames Theorem 1), :mod:`~hzd_cli.stages.optimize_slip_inspired`
  (ATRIAS, Zhao (63)) and :mod:`~hzd_cli.stages.optimize_collocation` (direct collocation of any cycle),
  the multi-domain ones writing :mod:`~hzd_cli.stages.multi_domain_result`;
* :mod:`~hzd_cli.stages.simulate` – the closed-loop hybrid system over several steps;
* :mod:`~hzd_cli.stages.stability` – Poincare map fixed point and eigenvalues;
* :mod:`~hzd_cli.stages.export` – joint trajectories for a robot's controller (Zhao (43), (53));
* :mod:`~hzd_cli.stages.validate`, :mod:`~hzd_cli.stages.validate_report` – the MuJoCo replay and its text;
* :mod:`~hzd_cli.stages.slip_gait` – a stable SLIP walk (``hzd slip``);
* :mod:`~hzd_cli.stages.robot_build` – ``hzd robot build`` and ``hzd robot show``;
* :mod:`~hzd_cli.stages.figures` – the papers' figures (``hzd plot``).
"""
