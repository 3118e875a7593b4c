"""Speed-up of ``hzd sweep`` from 1 to 2 Dask workers, and the engine's per-item overhead.

* the same small sweep (2 subjects x 2 output combinations x 2 speeds = 8 items, one
  optimize start + stability each) on a local cluster of 1, then 2 worker processes:
  wall-clock time with and without the cluster's start and stop, the sum of the items' own
  times (measured on the workers), the speed-up and the parallel efficiency
  (item time / (workers x wall time));
* the engine's overhead per item: a sweep of many items whose item function returns a
  canned result at once (Dask submission, scheduling, the result's transfer and its
  copy-on-write commit to the library, the progress line), against a real item's own time.

Usage: ``.venv/bin/python bench/bench_sweep.py [--items 200]`` (about 2 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

from hzd_cli.pipelines.sweep.cluster import dask_client
from hzd_cli.pipelines.sweep.command import SweepResult, run_sweep
from hzd_cli.pipelines.sweep.plan import SweepConfig

REPO = Path(__file__).resolve().parents[1]

#: The small sweep of the speed-up measurement.
SMALL = {"subject": [str(REPO / "data" / "subject1.csv"), str(REPO / "data" / "subject3.csv")],
         "outputs": ["Y1", "Y6"], "speed": [1.0, 1.1]}


def sweep(folder: Path, name: str, axes: dict[str, list], workers: int, item=None) -> tuple[SweepResult, float]:
    """Run a sweep of one start per item over ``axes``; its result and wall-clock time [s]."""
    config = folder / f"{name}.yaml"
    config.write_text(yaml.safe_dump({"sweep": {"base": {"starts": 1}, "axes": axes}}))
    start = time.perf_counter()
    kwargs = {"item": item} if item else {}
    result = run_sweep(SweepConfig(config=config, workers=workers, output=folder / f"{name}.h5"),
                       progress=lambda line: None, **kwargs)
    return result, time.perf_counter() - start


def cluster_seconds(workers: int) -> float:
    """Time to start a local cluster, run one trivial task (the workers' imports) and stop it."""
    start = time.perf_counter()
    with dask_client(None, workers) as (client, _):
        client.run(lambda: __import__("hzd_cli.pipelines.sweep.worker"))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--items", type=int, default=200, help="items of the overhead sweep")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="hzd-bench-sweep-"))
    rows = {}
    for workers in (1, 2):
        startup = cluster_seconds(workers)
        result, wall = sweep(folder, f"small{workers}", SMALL, workers)
        items = sum(e.seconds for e in result.entries)
        rows[workers] = (wall, startup, items, len(result.entries), result)
    n = rows[1][3]
    print(f"small sweep: {n} items (2 subjects x Y1, Y6 x 1.0, 1.1 m/s), statuses "
          f"{sorted({e.status for e in rows[1][4].entries})}")
    print(f"{'workers':>8}{'wall [s]':>11}{'cluster [s]':>13}{'wall - cluster':>16}{'item time [s]':>15}"
          f"{'mean item [s]':>15}{'efficiency':>12}")
    for workers, (wall, startup, items, count, _) in rows.items():
        print(f"{workers:>8}{wall:>11.1f}{startup:>13.1f}{wall - startup:>16.1f}{items:>15.1f}{items / count:>15.2f}"
              f"{items / (workers * wall):>12.2f}")
    (w1, s1, i1, _, _), (w2, s2, i2, _, _) = rows[1], rows[2]
    print(f"speed-up 1 -> 2 workers: {w1 / w2:.2f}x wall clock, {(w1 - s1) / (w2 - s2):.2f}x without the cluster's "
          f"start and stop")
    print(f"item time per item: {i1 / n:.2f} s on 1 worker, {i2 / n:.2f} s on 2 (both cores busy)")

    speeds = [round(0.8 + 0.5 * k / args.items, 6) for k in range(args.items)]
    startup = cluster_seconds(2)
    overhead, wall = _overhead(folder, speeds, _result_dict(rows[1][4]))
    per_item = (wall - startup) / len(overhead.entries)
    mean_item = i1 / n
    print(f"engine overhead: {len(overhead.entries)} canned items in {wall:.1f} s on 2 workers ({startup:.1f} s of "
          f"it the cluster) -> {1000 * per_item:.1f} ms per item (submit, schedule, return, library commit)")
    print(f"  against a real item's own time of {mean_item:.2f} s: {100 * per_item / mean_item:.2f} % "
          f"(ratio {per_item / mean_item:.4f}); on the real 1-worker sweep, wall - cluster - item time = "
          f"{(w1 - s1 - i1) / n:.3f} s per item")


def _result_dict(result: SweepResult) -> dict[str, Any]:
    """A real item's full result (with its gait) as the worker returned it, rebuilt from the library."""
    entry = next(e for e in result.entries if e.stable)
    record = result.library.gait(entry)
    return {"status": "ok", "reason": "", "cost": entry.cost, "max_magnitude": entry.max_magnitude,
            "v_hip": entry.v_hip, "step_length": entry.step_length, "gait_yaml": record.gait_yaml,
            "fixed_point": record.fixed_point.tolist(), "eigenvalues_real": record.eigenvalues.real.tolist(),
            "eigenvalues_imag": record.eigenvalues.imag.tolist(), "stability": {}, "worker": entry.worker,
            "finished": entry.finished}


def _overhead(folder: Path, speeds: list[float], canned_result: dict[str, Any]) -> tuple[SweepResult, float]:
    """A sweep whose items cost nothing: each returns the canned result under its own key and options."""
    def item(task: dict[str, Any]) -> dict[str, Any]:
        return {**canned_result, "key": task["key"], "options": task["options"], "seconds": 0.0}

    return sweep(folder, "overhead", {"subject": SMALL["subject"][:1], "speed": speeds}, 2, item=item)


if __name__ == "__main__":
    main()
