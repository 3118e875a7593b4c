"""Entry point of the ``hzd`` console script.

Its only import is the interrupt handling, installed before anything else is imported, so that
Ctrl-C during start-up too ends the command with exit code 130 and one line
(:mod:`hzd_cli.cli.interrupt`). ``from hzd_cli.cli.main import hzd`` gives the root group with
every subcommand (:mod:`hzd_cli.cli.commands`).
"""

from __future__ import annotations

from typing import Any

from hzd_cli.cli.interrupt import abort_on_interrupt


def main() -> None:
    """Console-script entry point."""
    with abort_on_interrupt():
        from hzd_cli.cli.commands import hzd

        hzd(prog_name="hzd")


def __getattr__(name: str) -> Any:
    """``hzd``: the root group, imported on first use (PEP 562)."""
    if name == "hzd":
        from hzd_cli.cli.commands import hzd

        return hzd
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
