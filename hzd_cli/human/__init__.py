"""Human motion capture -> one averaged sagittal step (the ``hzd prepare-data`` stage).

One concept per module, imported in this order by :mod:`hzd_cli.stages.prepare_data`:

* :mod:`~hzd_cli.human.text_table` – tab-separated numeric tables with error locations;
* :mod:`~hzd_cli.human.marker_files` – Fukuchi ``.txt`` and BMClab ``.trc`` marker trials;
* :mod:`~hzd_cli.human.force_files` – Fukuchi ``*grf.txt`` and BMClab ``.forces`` plates;
* :mod:`~hzd_cli.human.c3d_file`, :mod:`~hzd_cli.human.opensim_file` – C3D (ezc3d) and OpenSim .mot/.sto;
* :mod:`~hzd_cli.human.lab_axes` – vertical axis of a lab frame;
* :mod:`~hzd_cli.human.marker_map` – marker maps (presets in ``marker_maps/*.yaml``);
* :mod:`~hzd_cli.human.marker_set` – the default map (``fukuchi``);
* :mod:`~hzd_cli.human.hip_joint_centre` – Harrington 2007 and Bell 1990 hip centres;
* :mod:`~hzd_cli.human.clusters`, :mod:`~hzd_cli.human.static_trial` – static calibration, rigid fits;
* :mod:`~hzd_cli.human.gap_filling` – cut unseen ends, fill or refuse gaps;
* :mod:`~hzd_cli.human.body_points` – body points through a map (and clusters);
* :mod:`~hzd_cli.human.opensim_angles` – OpenSim IK angles as virtual markers;
* :mod:`~hzd_cli.human.trial_inputs` – one trial's markers, forces and points;
* :mod:`~hzd_cli.human.treadmill` – walking direction and speed on a treadmill;
* :mod:`~hzd_cli.human.filtering` – zero-phase Butterworth low-pass;
* :mod:`~hzd_cli.human.sagittal` – walking direction and projection to the sagittal plane;
* :mod:`~hzd_cli.human.segment_angles` – segment pitches and the subject-file angles;
* :mod:`~hzd_cli.human.gait_events` – heel strike, toe-off, foot flat, heel lift from markers;
* :mod:`~hzd_cli.human.plate_events` – heel strikes from force plates, agreement with markers;
* :mod:`~hzd_cli.human.steps` – cutting, time normalisation and averaging of steps;
* :mod:`~hzd_cli.human.trial_analysis` – one trial from markers (and plates) to its steps;
* :mod:`~hzd_cli.human.anthropometry` – segment lengths and height estimate;
* :mod:`~hzd_cli.human.sources` – citations and licences of the known datasets.

Conventions: lab coordinates are metres with Y vertical; sagittal coordinates are
(forward x, up z) in metres; angles are radians; times are seconds.
"""
