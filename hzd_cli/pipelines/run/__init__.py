"""``hzd run``: the whole pipeline from one YAML file, re-running only what changed.

Modules, each using only those listed before it:

* :mod:`~hzd_cli.pipelines.run.stages_table` – the stages a run drives, in order, and how
  their artifacts chain;
* :mod:`~hzd_cli.pipelines.run.plan` – the run's options and YAML sections, resolved into
  jobs before anything runs; ``run.yaml``;
* :mod:`~hzd_cli.pipelines.run.manifest` – the skip rule: run keys and ``run-manifest.json``;
* :mod:`~hzd_cli.pipelines.run.command` – :func:`run_pipeline` and its result.
"""
