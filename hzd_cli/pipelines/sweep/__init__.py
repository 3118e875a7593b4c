"""``hzd sweep``: a library of gaits from the product of axes, one optimize + stability per item, on Dask.

Modules, each using only those listed before it:

* :mod:`~hzd_cli.pipelines.sweep.plan` – the sweep's options and YAML, its items resolved
  and keyed before anything runs (the key decides what a resumed sweep runs again);
* :mod:`~hzd_cli.pipelines.sweep.worker` – one item on a worker: optimize, then stability,
  into the small plain result the library stores;
* :mod:`~hzd_cli.pipelines.sweep.driver` – submission, retries, results written as they
  arrive, progress lines, Ctrl-C and SIGTERM;
* :mod:`~hzd_cli.pipelines.sweep.cluster` – the Dask client: a scheduler by address or a
  local cluster;
* :mod:`~hzd_cli.pipelines.sweep.command` – :func:`run_sweep` and its result.

The library file itself is :mod:`hzd_cli.pipelines.library`'s.
"""
