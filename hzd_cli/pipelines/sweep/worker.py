"""One sweep item on a Dask worker: the optimize stage, then the stability stage on its artifact.

:func:`run_item` takes the plain task of :meth:`~hzd_cli.pipelines.sweep.plan.SweepItem.task`
and returns the small plain dict the library stores
(:meth:`~hzd_cli.pipelines.library.entry.Entry.of_result`): status, reason, cost (11), max
|eigenvalue| of the Poincare map, v_hip, step length, the gait YAML, fixed point and
eigenvalues, the worker and the time it took. Both stages write into a temporary folder of
the worker, since the worker may run on another machine than the library.
"""

from __future__ import annotations

import os
import socket
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from hzd_cli.errors import HzdError, InfeasibleError
from hzd_cli.io.artifact import read_artifact, utc_timestamp
from hzd_cli.pipelines.sweep.plan import PATH_OPTIONS
from hzd_cli.stages.optimize import OptimizeConfig, run_optimize
from hzd_cli.stages.stability import StabilityConfig, run_stability


def run_item(task: dict[str, Any]) -> dict[str, Any]:
    """Optimize and check one item in a temporary folder; the small plain result the library stores.

    An hzd error is an outcome (``infeasible``, ``failed``); any other exception propagates, so
    that Dask retries the item.
    """
    start = time.perf_counter()
    result = {"key": task["key"], "options": task["options"], "stability": task["stability"],
              "worker": f"{socket.gethostname()}:{os.getpid()}", "status": "ok", "reason": ""}
    with tempfile.TemporaryDirectory(prefix="hzd-sweep-item-") as tmp:
        result |= _optimize_and_check(task, Path(tmp))
    result["seconds"] = time.perf_counter() - start
    result["finished"] = utc_timestamp()
    return result


def _optimize_and_check(task: dict[str, Any], folder: Path) -> dict[str, Any]:
    options = {k: Path(v) if k in PATH_OPTIONS and v is not None else v for k, v in task["run_options"].items()}
    try:
        optimized = run_optimize(OptimizeConfig(**options, output=folder / "optimize.h5"))
    except InfeasibleError as error:
        return {"status": "infeasible", "reason": str(error)}
    except HzdError as error:
        return {"status": "failed", "reason": f"optimize: {error}"}
    with read_artifact(optimized.artifact, "optimize") as h5:
        gait_yaml = str(h5.attrs["gait_yaml"])
    out = {"cost": float(optimized.result.cost), "v_hip": float(optimized.spec.gait.v_hip),
           "step_length": optimized.step_length, "gait_yaml": gait_yaml, "optimize_seconds": optimized.result.seconds}
    try:
        checked = run_stability(StabilityConfig(gait=optimized.artifact, output=folder / "stability.h5",
                                                **task["stability"]))
    except HzdError as error:
        return out | {"status": "failed", "reason": f"stability: {error}"}
    r = checked.result
    top = float(np.max(r.magnitudes))
    return out | {"status": "ok" if r.stable else "unstable", "reason": "" if r.stable else
                  f"max |lambda| = {top:.4f} >= 1", "max_magnitude": top, "fixed_point": r.fixed_point.tolist(),
                  "eigenvalues_real": r.eigenvalues.real.tolist(), "eigenvalues_imag": r.eigenvalues.imag.tolist(),
                  "stability_seconds": checked.seconds}
