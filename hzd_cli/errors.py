"""Exceptions of hzd: one root, specific subclasses that carry the data a user needs.

Every error a user can cause (bad file, bad config, infeasible problem, a robot that
falls) is an :class:`HzdError`. The CLI prints its message, exits non-zero and writes
no artifact. Third-party failures are converted where they enter the package
(``raise RobotModelError(...) from error``).
"""

from __future__ import annotations

from pathlib import Path


class HzdError(Exception):
    """Root of all errors hzd reports to a user.

    Attributes:
        hint: One sentence that says how to fix the problem (may be empty).
    """

    exit_code: int = 1

    def __init__(self, message: str, hint: str = "") -> None:
        self.message = message
        self.hint = hint
        super().__init__(message if not hint else f"{message}\n  hint: {hint}")

    def __reduce__(self):
        """Pickled with its attributes: the subclasses' arguments are keyword-only, which Exception's own
        pickling does not pass, and an error crosses from a forked search or a Dask worker as raised."""
        return (_rebuilt, (type(self), self.args, dict(self.__dict__)))


def _rebuilt(cls: type, args: tuple, state: dict) -> HzdError:
    """An HzdError of class ``cls`` with Exception's ``args`` and the attributes ``state``."""
    error = cls.__new__(cls)
    Exception.__init__(error, *args)
    error.__dict__.update(state)
    return error


class ConfigError(HzdError):
    """A configuration value (YAML file or command-line flag) is wrong.

    Attributes:
        file: The YAML file, or None for a command-line flag.
        key: Dotted key of the offending entry (``fit-human.outputs``).
    """

    exit_code = 2

    def __init__(self, message: str, *, file: Path | str | None = None,
                 key: str | None = None, hint: str = "") -> None:
        self.file = file
        self.key = key
        where = []
        if file is not None:
            where.append(str(file))
        if key is not None:
            where.append(f"key '{key}'")
        prefix = ": ".join(where)
        super().__init__(f"{prefix}: {message}" if prefix else message, hint)


class InputDataError(HzdError):
    """An input data file (subject CSV, marker file, gait YAML) is malformed.

    Attributes:
        file: The offending file.
        row: 1-based line number in the file, when one line is at fault.
        column: Column or field name, when one column is at fault.
    """

    def __init__(self, message: str, *, file: Path | str, row: int | None = None,
                 column: str | None = None, hint: str = "") -> None:
        self.file = file
        self.row = row
        self.column = column
        where = str(file)
        if row is not None:
            where += f", line {row}"
        if column is not None:
            where += f", column '{column}'"
        super().__init__(f"{where}: {message}", hint)


class ArtifactError(HzdError):
    """An HDF5 artifact is of the wrong kind, of another schema version, or damaged.

    Attributes:
        file: The artifact file.
    """

    def __init__(self, message: str, *, file: Path | str, hint: str = "") -> None:
        self.file = file
        super().__init__(f"{file}: {message}", hint)


class RobotModelError(HzdError):
    """A robot description (URDF plus YAML) is inconsistent.

    Attributes:
        file: The URDF or YAML file at fault.
        name: The frame, joint, link or key that is missing or wrong.
    """

    def __init__(self, message: str, *, file: Path | str, name: str | None = None,
                 hint: str = "") -> None:
        self.file = file
        self.name = name
        super().__init__(f"{file}: {message}", hint)


class SingularDecouplingError(HzdError):
    """The decoupling matrix of the chosen outputs is singular in some domain.

    Attributes:
        domain: Name of the domain.
        condition: Condition number of the decoupling matrix.
    """

    def __init__(self, domain: str, condition: float, hint: str = "") -> None:
        self.domain = domain
        self.condition = condition
        super().__init__(
            f"domain '{domain}': the decoupling matrix of the outputs is singular "
            f"(condition number {condition:.3g}); the outputs do not determine the inputs",
            hint or "choose outputs that are mutually exclusive (one per actuated "
                    "degree of freedom), e.g. one of the combinations Y1..Y6")


class InfeasibleError(HzdError):
    """An optimization problem has no feasible point, or the solver failed to find one.

    Attributes:
        domain: Domain concerned, if one is.
        residuals: Constraint name -> violation at the best point found.
    """

    def __init__(self, message: str, *, domain: str | None = None,
                 residuals: dict[str, float] | None = None, hint: str = "") -> None:
        self.domain = domain
        self.residuals = residuals or {}
        self._detail = message
        where = f"domain '{domain}': " if domain else ""
        super().__init__(where + message, hint)

    @property
    def detail(self) -> str:
        """The message without its domain prefix."""
        return self._detail



class SimulationError(HzdError):
    """The closed-loop hybrid system left its admissible set (a fall, a scuff, slipping).

    Attributes:
        step: 0-based step index at which it happened (the message counts from 1, as the reports do).
        time: Simulation time in [s].
        domain: Name of the domain in which it happened.
        reason: Short machine-readable reason ("foot_below_ground", "normal_force", ...).
    """

    def __init__(self, message: str, *, step: int, time: float, domain: str,
                 reason: str, hint: str = "") -> None:
        self.step = step
        self.time = time
        self.domain = domain
        self.reason = reason
        super().__init__(f"step {step + 1}, t = {time:.4f} s, domain '{domain}': {message}", hint)   # as users count


class EngineError(HzdError):
    """An independent physics engine (MuJoCo) is missing, cannot load a model or cannot render.

    Attributes:
        engine: Name of the engine (``mujoco``).
    """

    def __init__(self, message: str, *, engine: str, hint: str = "") -> None:
        self.engine = engine
        super().__init__(f"{engine}: {message}", hint)


class Interrupted(BaseException):
    """Ctrl-C: raised in the main thread by the command line's SIGINT handler (:mod:`hzd_cli.cli.interrupt`).

    A ``BaseException``, as ``KeyboardInterrupt`` is, so that ``except Exception`` does not catch it;
    code that must react to Ctrl-C (the sweep keeps what it finished) catches it with ``KeyboardInterrupt``.
    """
