"""Human motion capture -> one averaged sagittal step (the computations of ``hzd prepare-data``).

No module here opens a file: the readers live in :mod:`hzd_cli.io.lab` and return the
types of :mod:`~hzd_cli.human.trials`. One concept per module, in the order the stage uses them:

* :mod:`~hzd_cli.human.trials` – the marker, force and OpenSim trials the readers return;
* :mod:`~hzd_cli.human.time_grid` – a time column checked and turned into a uniform grid;
* :mod:`~hzd_cli.human.lab_axes` – vertical axis of a lab frame;
* :mod:`~hzd_cli.human.marker_map` – marker maps as data (the mapping of a preset or YAML file);
* :mod:`~hzd_cli.human.hip_joint_centre` – Harrington 2007 and Bell 1990 hip centres;
* :mod:`~hzd_cli.human.clusters` – static calibration, rigid cluster fits;
* :mod:`~hzd_cli.human.gap_filling` – cut unseen ends, fill or refuse gaps;
* :mod:`~hzd_cli.human.body_points` – body points through a map (and clusters);
* :mod:`~hzd_cli.human.opensim_angles` – OpenSim IK angles as virtual markers;
* :mod:`~hzd_cli.human.force_clock` – a force trial on its marker trial's clock;
* :mod:`~hzd_cli.human.treadmill` – walking direction and speed on a treadmill;
* :mod:`~hzd_cli.human.filtering` – zero-phase Butterworth low-pass;
* :mod:`~hzd_cli.human.sagittal` – walking direction and projection to the sagittal plane;
* :mod:`~hzd_cli.human.segment_angles` – segment pitches and the subject-file angles;
* :mod:`~hzd_cli.human.gait_events` – heel strike, toe-off, foot flat, heel lift from markers;
* :mod:`~hzd_cli.human.plate_events` – heel strikes from force plates, agreement with markers;
* :mod:`~hzd_cli.human.steps` – cutting, time normalisation and averaging of steps;
* :mod:`~hzd_cli.human.trial_analysis` – one trial from markers (and plates) to its steps;
* :mod:`~hzd_cli.human.anthropometry` – segment lengths and height estimate;
* :mod:`~hzd_cli.human.subject` – the averaged subject the model takes (a subject file's content);
* :mod:`~hzd_cli.human.sources` – citations and licences of the known datasets.

Conventions: lab coordinates are metres with Y vertical; sagittal coordinates are
(forward x, up z) in metres; angles are radians; times are seconds.
"""
