"""Gait problems and their solvers: the parameters of a gait that meets the HZD conditions.

The problems (each turns a reference into a gait):

* :mod:`~hzd_cli.model.optimization.phzd_problem` – Ames 2011 Theorem 1 / Jiang (10) on a
  single domain: the human-data cost (11) over alpha under (C1)-(C3), closed form, no simulation;
* :mod:`~hzd_cli.model.optimization.slip_inspired` – Zhao's problem (52) with the SLIP reference
  (SC1-SC9, cost (59)) on ATRIAS's two domains, constraints by simulated steps;
* :mod:`~hzd_cli.model.optimization.collocation` – any cycle of a robot YAML as one sparse NLP by
  Hermite-Simpson direct collocation with exact first derivatives (Hereid et al. 2018), with
  :mod:`~hzd_cli.model.optimization.references` (what a gait is fitted to),
  :mod:`~hzd_cli.model.optimization.gait_search` (one IPOPT solve from a start),
  :mod:`~hzd_cli.model.optimization.gait_design` (the result) and
  :mod:`~hzd_cli.model.optimization.design_check` (the simulator's and the Poincare map's verdict).

Shared by the problems: :mod:`~hzd_cli.model.optimization.walking_rates` (bounds on the walking
functions' rates) and :mod:`~hzd_cli.model.optimization.damped_limit` (the solver variables in which
their critically damped limit is a point).

The solvers:

* :mod:`~hzd_cli.model.optimization.sparse_nlp` – the protocol of a sparse NLP and its result;
* :mod:`~hzd_cli.model.optimization.ipopt_solver` – IPOPT (bundled with casadi) on it;
* :mod:`~hzd_cli.model.optimization.derivative_check` – its derivatives against differences;
* :mod:`~hzd_cli.model.optimization.constrained_least_squares`,
  :mod:`~hzd_cli.model.optimization.feasibility`, :mod:`~hzd_cli.model.optimization.multi_domain` –
  the first-order solvers of the simulated-step problem (Levenberg-Marquardt restoration and a
  composite-step SQP over difference Jacobians).
"""
