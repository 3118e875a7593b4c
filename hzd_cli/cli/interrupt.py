"""Ctrl-C: any command, at any moment, stops with exit code 130 and one line on stderr.

SIGINT raises :class:`~hzd_cli.errors.Interrupted` (a ``BaseException``, so that neither
``except Exception`` nor click's handling of ``KeyboardInterrupt`` catches it); the files being written are removed
by their writers' ``finally`` clauses (artifacts are written to a temporary file and renamed,
:mod:`hzd_cli.io.artifact`). Some libraries catch ``BaseException`` around optional imports
(trimesh does, for each of its optional dependencies) and would swallow the interrupt: so from
the first SIGINT on, the interrupt is raised again every :data:`REPEAT_S` seconds until it
reaches :func:`abort_on_interrupt`, except while it is being handled (cleanup code runs). Such a
library may also fail later on what it swallowed (trimesh leaves a placeholder for the module whose
import was interrupted, and the next annotation that uses it raises TypeError): any exception that
ends the command after a SIGINT arrived is that interrupt's consequence and ends it as one.
Where Python cannot propagate the interrupt (a weakref callback of the import system, a
``__del__``) it would print it as "Exception ignored"; such an interrupt is dropped silently,
since the repeated one arrives next. Nor is it raised inside the import system (for up to
:data:`IMPORT_WAIT_S`): an exception thrown into a compiled module's initialisation can abort the
interpreter, so the repeated interrupt raises it once the import has returned.

Standard library (and hzd_cli.errors) only: installed before anything heavy is imported.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import time
from collections.abc import Iterator
from types import FrameType
from typing import Any

from hzd_cli.errors import Interrupted

#: Exit code of a command stopped by SIGINT (128 + 2, as a shell reports it).
EXIT_INTERRUPTED = 130
#: Period of the repeated interrupt after the first SIGINT [s].
REPEAT_S = 0.1
#: The one line printed on stderr.
MESSAGE = "hzd: interrupted"
#: Longest an interrupt waits for an import to return before it is raised inside it anyway [s].
IMPORT_WAIT_S = 10.0

_received: list[float] = []     # the monotonic times of the SIGINTs this process received


def _being_handled() -> bool:
    """True while an :class:`Interrupted` is propagating (an except or finally clause runs for it)."""
    error = sys.exc_info()[1]
    while error is not None:
        if isinstance(error, Interrupted):
            return True
        error = error.__context__
    return False


def _inside_import(frame: FrameType | None) -> bool:
    """True while the import system is on the stack (a module's initialisation runs)."""
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib."):
            return True
        frame = frame.f_back
    return False


def _may_raise(frame: FrameType | None) -> bool:
    """Whether the interrupt may be raised at this frame now (module docstring)."""
    if _being_handled():
        return False
    return not (_inside_import(frame) and time.monotonic() - _received[0] < IMPORT_WAIT_S)


def _on_sigint(_signum: int, frame: FrameType | None) -> None:
    _received.append(time.monotonic())
    if hasattr(signal, "setitimer"):
        signal.signal(signal.SIGALRM, _on_repeat)
        signal.setitimer(signal.ITIMER_REAL, REPEAT_S, REPEAT_S)
    if _may_raise(frame):
        raise Interrupted


def _on_repeat(_signum: int, frame: FrameType | None) -> None:
    if _may_raise(frame):
        raise Interrupted


def _stop_repeating() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "setitimer"):
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, signal.SIG_IGN)


def _exit_interrupted() -> None:
    _stop_repeating()
    sys.stderr.write(MESSAGE + "\n")
    sys.stderr.flush()
    sys.exit(EXIT_INTERRUPTED)


@contextlib.contextmanager
def abort_on_interrupt() -> Iterator[None]:
    """Run the body with SIGINT raising :class:`Interrupted`; on it, print :data:`MESSAGE` and exit 130.

    However the body ends (an error's own exit code too), the repeated interrupt is stopped first.
    """
    signal.signal(signal.SIGINT, _on_sigint)
    previous_hook = sys.unraisablehook

    def drop_interrupts(unraisable: Any) -> None:
        if not isinstance(unraisable.exc_value, Interrupted):
            previous_hook(unraisable)

    sys.unraisablehook = drop_interrupts
    try:
        yield
    except Interrupted:
        _exit_interrupted()
    except Exception:
        if not _received:
            raise
        _exit_interrupted()
    finally:
        _stop_repeating()
        sys.unraisablehook = previous_hook
