"""The root click group ``hzd``; command modules register their subcommands on it."""

from __future__ import annotations

import click

from hzd_cli.cli.progress import show_progress_on_terminal
from hzd_cli.cli.versions import version_text


def _print_versions(ctx: click.Context, _param: click.Parameter, value: bool) -> None:
    if value and not ctx.resilient_parsing:
        click.echo(version_text())
        ctx.exit()


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.option("--version", is_flag=True, expose_value=False, is_eager=True, callback=_print_versions,
              help="Show the versions of hzd, Python, numpy, scipy, pin, casadi (IPOPT), mujoco and exit.")
def hzd() -> None:
    """Provably stable bipedal walking gaits from human walking data.

    Pipeline: prepare-data -> fit -> optimize -> simulate -> stability ->
    export-trajectory ("hzd run CONFIG" chains them). Every stage writes one
    self-describing HDF5 artifact; "hzd COMMAND --help" explains each option.
    """
    show_progress_on_terminal()
