"""The root click group ``hzd``; command modules register their subcommands on it."""

from __future__ import annotations

import click

from hzd_cli import __version__
from hzd_cli.cli.progress import show_progress_on_terminal


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(__version__, prog_name="hzd")
def hzd() -> None:
    """Provably stable bipedal walking gaits from human walking data.

    Pipeline: prepare-data -> fit -> optimize -> simulate -> stability ->
    export-trajectory ("hzd run CONFIG" chains them). Every stage writes one
    self-describing HDF5 artifact; "hzd COMMAND --help" explains each option.
    """
    show_progress_on_terminal()
