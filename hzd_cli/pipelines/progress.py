"""Where the pipelines' progress lines go unless the caller takes them: stderr, one line each.

``hzd run`` and ``hzd sweep`` take a ``progress`` callable (a test or a bench passes its own);
stderr keeps stdout for the report and the ``--json`` summary.
"""

from __future__ import annotations

import sys


def print_stderr(line: str) -> None:
    """Print one progress line on stderr at once."""
    print(line, file=sys.stderr, flush=True)
