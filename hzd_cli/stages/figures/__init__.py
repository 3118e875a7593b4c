"""The ``hzd plot`` stage: figures of any artifact as PNG files (and an animated GIF).

* :mod:`~hzd_cli.stages.figures.plot` – the stage: which figures each artifact kind gets;
* :mod:`~hzd_cli.stages.figures.style` – shared colours, labels and file naming;
* :mod:`~hzd_cli.stages.figures.outputs` – human data against fits and gaits;
* :mod:`~hzd_cli.stages.figures.simulation` – outputs, phase portraits, torques and forces of a run;
* :mod:`~hzd_cli.stages.figures.stability` – Poincare eigenvalues;
* :mod:`~hzd_cli.stages.figures.stick` – stick figures of the robot;
* :mod:`~hzd_cli.stages.figures.walk` – walking tiles and the animation.
"""
