"""Progress lines of long stages: the model and stages log them (``logging``, INFO), the command
line shows them on stderr when stderr is a terminal, so that ``--json`` output, logs and tests
stay clean."""

from __future__ import annotations

import logging
import sys

_HANDLER_NAME = "hzd-terminal-progress"


def show_progress_on_terminal() -> None:
    """Route INFO records of ``hzd_cli`` to stderr if it is a terminal (once per process)."""
    logger = logging.getLogger("hzd_cli")
    if not sys.stderr.isatty() or any(h.get_name() == _HANDLER_NAME for h in logger.handlers):
        return
    handler = logging.StreamHandler(sys.stderr)
    handler.set_name(_HANDLER_NAME)
    handler.setFormatter(logging.Formatter("%(message)s"))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
