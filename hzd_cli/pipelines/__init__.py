"""The commands that drive the stages: a whole run, a sweep into a gait library, the library's queries, the papers.

Three packages, none using another (an import-linter contract holds this and the order below):

* :mod:`~hzd_cli.pipelines.run` – ``hzd run``: every stage of a YAML file, re-running only
  what changed;
* :mod:`~hzd_cli.pipelines.sweep` – ``hzd sweep``: optimize + stability per item on Dask,
  into a library;
* :mod:`~hzd_cli.pipelines.reproduce` – ``hzd reproduce``: the papers' experiments and
  their reports.

Below them, what run and sweep use:

* :mod:`~hzd_cli.pipelines.library` – the library file and ``hzd library``;
* :mod:`~hzd_cli.pipelines.stage_options` – a stage's options as a pipeline handles them:
  the files they name, the options the pipeline sets itself, plain values;
* :mod:`~hzd_cli.pipelines.keys` – the keys that decide what is not run again;
* :mod:`~hzd_cli.pipelines.progress` – progress lines on stderr.
"""
