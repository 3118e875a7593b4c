"""The Dask cluster a sweep runs on: a scheduler given by address, else a local cluster.

A local cluster has one single-threaded worker process per core (:func:`default_workers`),
since an item is one process's numerical work; it listens on 127.0.0.1 only and is stopped
with the sweep. A scheduler given by address must be reachable and have a worker within
:data:`CONNECT_TIMEOUT` and :data:`WORKER_TIMEOUT` seconds, or the sweep stops before
anything runs with a message that says how to start one.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator
from typing import Any

from hzd_cli.errors import ConfigError

#: Seconds to wait for a scheduler given by address, and for its first worker.
CONNECT_TIMEOUT, WORKER_TIMEOUT = 20, 60


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None) -> Iterator[tuple[Any, str]]:
    """A Dask client: of the scheduler at ``scheduler``, else of a local cluster started and stopped here.

    Yields:
        The client and a description of the cluster for the report.
    """
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError) as error:
            raise ConfigError(f"cannot reach the Dask scheduler at {scheduler} ({error})", key="--scheduler",
                              hint="start one ('dask scheduler', then 'dask worker ADDRESS') or leave out "
                                   "--scheduler to run on a local cluster") from error
        with client:
            try:
                client.wait_for_workers(1, timeout=WORKER_TIMEOUT)
            except TimeoutError as error:
                raise ConfigError(f"the Dask scheduler at {scheduler} has had no worker for {WORKER_TIMEOUT} s",
                                  key="--scheduler", hint="start one: dask worker ADDRESS") from error
            yield client, f"the Dask scheduler at {scheduler} ({len(client.nthreads())} workers)"
        return
    n = workers or default_workers()
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address="127.0.0.1:0", silence_logs=logging.CRITICAL) as cluster, \
            Client(cluster) as client:
        yield client, f"a local Dask cluster of {n} worker process{'es' if n > 1 else ''}"


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1

