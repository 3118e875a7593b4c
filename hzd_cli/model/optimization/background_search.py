"""A gait search started beside this process's own work, its result taken only if needed.

IPOPT and the transcription run on one core, so on a machine with two a second search costs no
wall time while this process works: the collocation stage designs the robot's reference subject
in a forked process while it tries the user's subject from its own fit, and uses that design only
if the fit gives no gait. With ``parallel=False`` the search runs in this process, when asked for.
The forked search logs no progress lines: those on stderr are this process's solve.
"""

from __future__ import annotations

import multiprocessing
import signal
from dataclasses import replace
from typing import TYPE_CHECKING

from hzd_cli.errors import HzdError, InfeasibleError
from hzd_cli.model.optimization.gait_search import search_gait

if TYPE_CHECKING:
    from multiprocessing.connection import Connection
    from multiprocessing.process import BaseProcess

    from hzd_cli.model.dynamics.hybrid_system import HybridSystem
    from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
    from hzd_cli.model.optimization.gait_design import GaitDesign
    from hzd_cli.model.optimization.ipopt_solver import IpoptOptions
    from hzd_cli.model.optimization.references.reference import Reference


class BackgroundSearch:
    """``search_gait(system, reference, settings, options)`` in a forked process from ``__enter__``
    (``parallel``) or in this one at the first :meth:`result`; the forked process ends at ``__exit__``.

    The process is forked with the search's arguments (a fork passes them as they are; the model
    holds Pinocchio objects, which do not pickle), and only its answer comes back through a pipe:
    the design, or the :class:`~hzd_cli.errors.InfeasibleError` it raised, raised here.
    """

    def __init__(self, system: HybridSystem, reference: Reference, settings: TranscriptionSettings,
                 options: IpoptOptions, parallel: bool) -> None:
        self._args = (system, reference, settings, options)
        self._parallel = parallel
        self._process: BaseProcess | None = None
        self._answer: Connection | None = None
        self._design: GaitDesign | None = None

    def __enter__(self) -> "BackgroundSearch":
        if self._parallel:
            context = multiprocessing.get_context("fork")
            self._answer, sender = context.Pipe(duplex=False)
            quiet = (*self._args[:3], replace(self._args[3], progress_every=0))   # one solve's progress on stderr
            self._process = context.Process(target=_search, args=(quiet, sender), daemon=True)
            self._process.start()
            sender.close()                   # the child's end: a child that dies closes the pipe
        return self

    def __exit__(self, *exc) -> None:
        if self._process is not None:
            self._process.terminate()
            self._process.join()
            self._answer.close()
            self._process = None

    def result(self) -> GaitDesign:
        """The search's design (waits for the forked process); raises what the search raised."""
        if self._design is None:
            self._design = self._received() if self._process is not None else search_gait(*self._args)
        return self._design

    def _received(self) -> GaitDesign:
        try:
            kind, value = self._answer.recv()
        except EOFError:
            self._process.join()             # the pipe closed as it exited: its exit code is on the way
            raise InfeasibleError(f"the background search ended without an answer (exit code "
                                  f"{self._process.exitcode})", hint="run with --workers 1") from None
        if kind == "error":
            raise value
        return value


def _search(args: tuple, sender: Connection) -> None:
    """The forked process: the search's design, or the error it raised (any HzdError, as the search
    in this process would raise it), sent back. Ctrl-C is the parent's to handle (it ends this
    process), so it prints nothing here."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        answer = ("design", search_gait(*args))
    except HzdError as error:
        answer = ("error", error)
    sender.send(answer)
    sender.close()
