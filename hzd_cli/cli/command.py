"""Thin click commands generated from a stage's configuration dataclass.

Each stage command gets, besides one option per config field:
``--config FILE`` (YAML; the stage's section or flat options) and ``--json`` (print
the result summary as one JSON object on stdout). Errors of hzd are printed on
stderr as ``error: ...`` with a non-zero exit code.
"""

from __future__ import annotations

import dataclasses
import functools
import sys
import typing
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

import click

from hzd_cli.errors import HzdError
from hzd_cli.io.config import is_required, load_yaml, resolve, section_of
from hzd_cli.io.json_text import json_text
from hzd_cli.io.path_checks import check_paths


class StageResult(Protocol):
    """What a stage function returns: something that can summarize itself."""

    def summary(self) -> dict[str, Any]:
        """Small JSON-serializable summary (for ``--json`` and ``hzd run``)."""

    def report(self) -> str:
        """Human-readable table printed after the run."""


def run_guarded(fn: Callable[[], Any]) -> Any:
    """Run ``fn``; turn an :class:`HzdError` into a message on stderr and an exit code."""
    try:
        return fn()
    except HzdError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(error.exit_code)


def _click_type(hint: Any, fld: dataclasses.Field) -> tuple[Any, bool]:
    """Click parameter type and 'multiple' flag for a dataclass field type."""
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin is typing.Union or type(None) in args:
        inner = [a for a in args if a is not type(None)]
        return _click_type(inner[0], fld)
    if origin is list:
        return _click_type(args[0], fld)[0], True
    if hint is Path:
        return click.Path(path_type=Path), False
    if hint is str and fld.metadata.get("choices"):
        return click.Choice(fld.metadata["choices"]), False
    return {int: int, float: float, str: str, bool: bool}[hint], False


def _params_for(cls: type) -> list[click.Parameter]:
    params: list[click.Parameter] = []
    hints = typing.get_type_hints(cls)
    for fld in dataclasses.fields(cls):
        meta = fld.metadata
        ptype, multiple = _click_type(hints[fld.name], fld)
        dashed = fld.name.replace("_", "-")
        has_default = not is_required(fld)
        default = fld.default if fld.default is not dataclasses.MISSING else (
            fld.default_factory() if fld.default_factory is not dataclasses.MISSING else None)
        text = meta.get("help", "")
        if meta.get("positional"):
            params.append(click.Argument([fld.name], type=ptype, required=False,
                                         nargs=-1 if multiple else 1,
                                         metavar=meta.get("metavar") or dashed.upper()))
            continue
        if hints[fld.name] is bool:
            decls = [f"--{dashed}/--no-{dashed}"]
        else:
            decls = [f"--{dashed}"] + ([meta["short"]] if meta.get("short") else [])
        shown = default if has_default and default not in (None, []) else None
        params.append(click.Option(decls + [fld.name], type=ptype, multiple=multiple,
                                   default=None, help=text + (f"  [default: {shown}]" if shown is not None else
                                                              ("" if has_default else "  [required]")),
                                   metavar=meta.get("metavar")))
    return params


def stage_command(group: click.Group, name: str, cls: type, section: str, help: str,
                  params: list[click.Parameter] | None = None) -> Callable[[Callable[..., StageResult]], Callable]:
    """Register ``fn(config) -> StageResult`` as a subcommand of ``group``.

    Args:
        group: The click group (``hzd`` or a subgroup).
        name: Command name.
        cls: The stage's configuration dataclass.
        section: Its section name in YAML files (``fit-human``).
        help: Text of ``hzd NAME --help``.
        params: Extra click parameters handled by the command itself (passed as kwargs).
    """

    def decorator(fn: Callable[..., StageResult]) -> Callable:
        extra_names = [p.name for p in (params or [])]

        @functools.wraps(fn)
        def callback(**kwargs: Any) -> None:
            ctx = click.get_current_context()
            config_file = kwargs.pop("config_file")
            as_json = kwargs.pop("as_json")
            extra = {k: kwargs.pop(k) for k in extra_names}

            def work() -> StageResult:
                flags = {}
                for key, value in kwargs.items():
                    source = ctx.get_parameter_source(key)
                    explicit = source is click.core.ParameterSource.COMMANDLINE
                    if explicit and value not in (None, ()):
                        flags[key] = list(value) if isinstance(value, tuple) else value
                file_values, prefix = ({}, "")
                if config_file is not None:
                    file_values, prefix = section_of(load_yaml(config_file), section, config_file)
                config = resolve(cls, file_values=file_values, file=config_file, prefix=prefix, flags=flags)
                check_paths(config, section, [("--config", config_file)] if config_file is not None else [])
                result = fn(config, **extra)
                if as_json:
                    click.echo(json_text(result.summary(), sort_keys=True))
                else:
                    click.echo(result.report())
                return result

            run_guarded(work)

        command = click.Command(name, callback=callback, help=help, params=_params_for(cls) + (params or []) + [
            click.Option(["--config", "config_file"], type=click.Path(path_type=Path), default=None,
                         help=f"YAML file with options (its '{section}' section, or flat options); "
                              "flags given here win over the file."),
            click.Option(["--json", "as_json"], is_flag=True, default=False,
                         help="Print the result summary as one JSON object on stdout."),
        ])
        group.add_command(command)
        return fn

    return decorator
