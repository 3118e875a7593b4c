"""What a gait is made of: outputs and the walking functions they follow (Ames (9)-(16), Zhao (26)-(31)).

* :mod:`~hzd_cli.model.outputs.jet` – value, Jacobian, rate and drift of a function of the state;
* :mod:`~hzd_cli.model.outputs.taylor_jet` – the same along a motion, with exact state derivatives (collocation);
* :mod:`~hzd_cli.model.outputs.definitions` – each output of walking, written once for human and robot;
* :mod:`~hzd_cli.model.outputs.walking_functions` – linear, CWF and ECWF with their derivatives;
* :mod:`~hzd_cli.model.outputs.function_fit` – least-squares fit of one walking function (Ames (12));
* :mod:`~hzd_cli.model.outputs.gait` – the parameters of every output of a gait;
* :mod:`~hzd_cli.model.outputs.human_kinematics` – a subject's step as the outputs see it;
* :mod:`~hzd_cli.model.outputs.human_outputs` – human output data and the human-data cost (Ames (11));
* :mod:`~hzd_cli.model.outputs.human_fit` – the walking functions fitted to a subject, as a gait (Ames (12), Zhao (26)).
"""
