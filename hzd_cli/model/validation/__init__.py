"""Validation of a gait in an independent physics engine (MuJoCo), Zhao (54)-(55).

Adapters only: no file I/O, no printing (progress goes to ``logging``). One concept per module:

* :mod:`~hzd_cli.model.validation.engine` -- the one import of ``mujoco`` (offscreen backend, install hint);
* :mod:`~hzd_cli.model.validation.engine_settings` -- :class:`EngineSettings`, the same for every robot;
* :mod:`~hzd_cli.model.validation.mujoco_model` -- :class:`MujocoRobot`: the MuJoCo copy of a
  :class:`~hzd_cli.model.robot.robot.Robot` from its URDF text and YAML description;
* :mod:`~hzd_cli.model.validation.stick_figure` -- the copy's massless visual geometry;
* :mod:`~hzd_cli.model.validation.stance_labels` -- canonical (stance/swing) against physical (left/right);
* :mod:`~hzd_cli.model.validation.phase_schedule` -- the exported step as a function of tau;
* :mod:`~hzd_cli.model.validation.position_kinematics` -- tau(q) cheaply, at every physics step;
* :mod:`~hzd_cli.model.validation.contact_sensing` -- the engine's contact forces, depths and point motion;
* :mod:`~hzd_cli.model.validation.human_inspired_feedback` -- the gait's human-inspired controller at an engine state;
* :mod:`~hzd_cli.model.validation.replay` -- :class:`Replay`: PD tracking of the step (or the human-inspired
  controller), foot strikes, falls, slips;
* :mod:`~hzd_cli.model.validation.step_figures` -- a walk as per-step figures; hzd's own steps;
* :mod:`~hzd_cli.model.validation.validation_summary` -- the figures of a replay against hzd's;
* :mod:`~hzd_cli.model.validation.video_frames` -- offscreen frames (arrays; the stage writes the file).
"""
