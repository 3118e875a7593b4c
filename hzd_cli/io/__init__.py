"""Files: everything hzd reads or writes goes through here (the model and human data open none).

* :mod:`~hzd_cli.io.config` – typed stage configuration from YAML and flags;
* :mod:`~hzd_cli.io.artifact` – HDF5 artifacts, one per stage run (docs/artifacts.md);
* :mod:`~hzd_cli.io.subject_csv` – subject files ``data/subjectN.csv`` (docs/formats.md);
* :mod:`~hzd_cli.io.lab` – the lab-data readers of ``hzd prepare-data`` (C3D, TRC, OpenSim, marker maps);
* :mod:`~hzd_cli.io.gait_file` – gaits: ``optimize`` artifacts or hand-written YAML;
* :mod:`~hzd_cli.io.trajectory_file` – exported joint trajectories (HDF5, CSV, YAML);
* :mod:`~hzd_cli.io.robot_file` – robot YAML files (docs/robots.md);
* :mod:`~hzd_cli.io.robot_library` – robots by shipped name, robot YAML or URDF;
* :mod:`~hzd_cli.io.published_subjects` – the papers' kneed-biped parameter sets;
* :mod:`~hzd_cli.io.shipped_files` – where the robots, subject data and paper configurations lie;
* :mod:`~hzd_cli.io.video_file` – animations as GIF or MP4.
"""
