"""Lab data files: the readers of ``hzd prepare-data`` (the computations are in :mod:`hzd_cli.human`).

Every reader returns a type of :mod:`hzd_cli.human.trials` in SI units with lab Y vertical;
every problem is an :class:`~hzd_cli.errors.InputDataError` (or, for marker maps, a
:class:`~hzd_cli.errors.ConfigError`) naming the file, the line and the column or key.

* :mod:`~hzd_cli.io.lab.text_table` – tab-separated numeric tables with error locations;
* :mod:`~hzd_cli.io.lab.marker_files` – Fukuchi ``.txt`` and BMClab ``.trc`` marker trials (and the dispatch by type);
* :mod:`~hzd_cli.io.lab.force_files` – Fukuchi ``*grf.txt`` and BMClab ``.forces`` plates;
* :mod:`~hzd_cli.io.lab.c3d_file` – C3D markers and force plates through ezc3d, and a C3D writer;
* :mod:`~hzd_cli.io.lab.opensim_file` – OpenSim ``.mot``/``.sto`` tables: GRF and IK angles;
* :mod:`~hzd_cli.io.lab.marker_map_file` – marker-map presets (``marker_maps/*.yaml``) and YAML files;
* :mod:`~hzd_cli.io.lab.marker_set` – the default map (``fukuchi``) and its body points;
* :mod:`~hzd_cli.io.lab.trial_inputs` – one trial's markers, forces and body points;
* :mod:`~hzd_cli.io.lab.static_trial` – the standing trial: cluster calibration or segment lengths.
"""
