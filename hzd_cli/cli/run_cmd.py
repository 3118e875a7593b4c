"""``hzd run CONFIG.yaml``: every stage of a YAML configuration, re-running only what changed."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from hzd_cli.cli.command import run_guarded
from hzd_cli.cli.group import hzd
from hzd_cli.io.json_text import json_text
from hzd_cli.pipelines.run.config import RunConfig

HELP = """Run the pipeline of a YAML configuration, stage after stage.

\b
Sections (a stage runs iff its section is present; each holds exactly
the options of that stage's command, see 'hzd COMMAND --help'):
  prepare-data       hzd prepare-data: raw marker trials -> subject file
  fit-human          hzd fit: walking functions fitted to the subject
  optimize-phzd      hzd optimize: PHZD gait closest to the human data
  simulate           hzd simulate: closed-loop steps of the gait
  stability          hzd stability: Poincare eigenvalues of the gait
  export-trajectory  hzd export-trajectory: joint trajectories of the gait
  figures            hzd plot (gif, dpi): figures of every artifact written
  run                this command's own options (output)

\b
The run chains the stages: the prepared subject file feeds fit-human and
optimize-phzd unless they name a subject; optimize-phzd takes the fit-human
artifact as its fit (and the fit's subject); simulate, stability and
export-trajectory take the optimize-phzd artifact as their gait. Every
file goes into the output folder: <DIR>/<stage>.h5, the figures into
<DIR>/figures/<stage>/, the resolved configuration into <DIR>/run.yaml.
Relative paths are relative to the current folder, as on the command line.

\b
Skip rule: a stage is skipped ("skipped: inputs unchanged") when its files
exist unchanged and were made from the same resolved section, the same
input files (sha256) and the same hzd code (version and sources), as
recorded in <DIR>/run-manifest.json. A stage whose input artifact changed
re-runs, and so do the stages after it that read its artifact; --force
re-runs all. A failing stage stops the run with its message; the files of
the stages before it stay. One line per stage on stderr shows progress.

Example: hzd run configs/default.yaml"""

#: The help of each option, from the run section's dataclass.
OPTION_HELP = {f.name: f.metadata["help"] for f in dataclasses.fields(RunConfig)}


@hzd.command("run", help=HELP)
@click.argument("config", type=click.Path(path_type=Path), metavar="CONFIG.yaml")
@click.option("-o", "--output", type=click.Path(path_type=Path), default=None, metavar="DIR",
              help=OPTION_HELP["output"])
@click.option("--force", is_flag=True, default=False, help=OPTION_HELP["force"])
@click.option("--json", "as_json", is_flag=True, default=False,
              help="Print the run's summary (per stage: status, artifact, seconds, the stage's summary) as one "
                   "JSON object on stdout.")
def run_command(config: Path, output: Path | None, force: bool, as_json: bool) -> None:
    def work() -> None:
        from hzd_cli.pipelines.run.command import run_pipeline  # only when the command runs (start-up: docs/performance.md)

        result = run_pipeline(RunConfig(config=config, output=output, force=force))
        click.echo(json_text(result.summary(), sort_keys=True) if as_json else result.report())

    run_guarded(work)
