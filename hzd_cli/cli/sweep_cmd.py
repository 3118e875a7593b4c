"""``hzd sweep CONFIG.yaml``: a gait library from the product of axes, on Dask distributed."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from hzd_cli.cli.command import run_guarded
from hzd_cli.cli.group import hzd
from hzd_cli.io.json_text import json_text
from hzd_cli.pipelines.sweep.config import SweepConfig

HELP = """Build a library of gaits: optimize + stability for every item of a sweep.

\b
The YAML (flat, or under 'sweep:') holds:
  base       optimize-phzd options every item shares, or a YAML file
             whose optimize-phzd (and stability) sections give them
  axes       option -> list of values; the items are their product
             (subject, robot, outputs, actuation, hzd, speed and
             step_length as constraints, max_step_time, epsilon, seed...)
  items      and/or an explicit list of option sets (over the base)
  stability  options of the stability check (default verify: false)
  output, workers, scheduler   as the flags below (flags win)

\b
Runs on Dask distributed: without --scheduler a local cluster of --workers
processes (one thread each) is started and stopped; with --scheduler
tcp://HOST:PORT the items go to that cluster (its workers need hzd
installed and the input files at the same absolute paths).
Each result is written to the library as it arrives (one index row per
item, one group per gait; layout in hzd_cli/pipelines/library/library_file.py). An
infeasible, unstable or failing item is recorded with its reason and the
sweep goes on; a task that raised is retried twice, an item whose worker
died is rescheduled. Run the command again to resume an interrupted sweep:
items already in the library are not recomputed (only 'error' ones are).
One progress line per result on stderr: done, failed, remaining, time left.

Example: hzd sweep configs/sweep_fast.yaml --workers 2 -o out/sweep/fast.h5"""

OPTION_HELP = {f.name: f.metadata["help"] for f in dataclasses.fields(SweepConfig)}


@hzd.command("sweep", help=HELP)
@click.argument("config", type=click.Path(path_type=Path), metavar="CONFIG.yaml")
@click.option("--scheduler", default=None, metavar="ADDRESS", help=OPTION_HELP["scheduler"])
@click.option("--workers", type=click.IntRange(min=1), default=None, metavar="N", help=OPTION_HELP["workers"])
@click.option("-o", "--output", type=click.Path(path_type=Path), default=None, metavar="LIBRARY.h5",
              help=OPTION_HELP["output"])
@click.option("--json", "as_json", is_flag=True, default=False,
              help="Print the sweep's summary (counts per status, stable fraction, time) as one JSON object on stdout.")
def sweep_command(config: Path, scheduler: str | None, workers: int | None, output: Path | None,
                  as_json: bool) -> None:
    def work() -> None:
        from hzd_cli.pipelines.sweep.command import run_sweep  # only when the command runs (start-up: docs/performance.md)

        result = run_sweep(SweepConfig(config=config, scheduler=scheduler, workers=workers, output=output))
        click.echo(json_text(result.summary(), sort_keys=True) if as_json else result.report())

    run_guarded(work)
