"""The plan of ``hzd sweep CONFIG.yaml``: its options and every item, resolved and keyed before anything runs.

The YAML (flat, or under a ``sweep:`` section) names a base experiment and the axes::

    base:                  # optimize-phzd options every item shares, or a YAML file whose
      starts: 1            # optimize-phzd (and stability) sections give them
    axes:                  # option -> values; the items are their product
      subject: [data/subject1.csv, data/subject2.csv]
      outputs: [Y1, Y6]
      speed: [0.9, 1.2]
    items:                 # and/or an explicit list of option sets (over the base)
      - {subject: data/subject3.csv, outputs: Y3, step_length: 0.55}
    stability: {verify: false}   # options of the stability check (default: no perturbed run)
    output: out/sweep/lib.h5     # the library [default: out/sweep/<config stem>.h5]
    workers: 2                   # processes of the local cluster [default: one per core]
    scheduler: tcp://host:8786   # an existing Dask scheduler instead of a local cluster

An axis may be any optimize-phzd option but ``output`` (subject files, robot, params,
outputs, actuation, hzd, speed or step_length as constraints, max_step_time, epsilon,
starts, seed). Every option is checked here, naming the file and key, so that a mistake
stops the sweep before a worker starts.

Resume: an item's key (:func:`item_key`) is the sha256 of its resolved optimize-phzd and
stability options, the sha256 of every file it reads (subject, fit, robot files) and the
package version (not hzd's sources: after changing the code, write a new library). Items
whose key is in the library with a final status (ok, unstable, infeasible, failed) are not
run again; items recorded as ``error`` (an exception or a lost worker) are.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hzd_cli.errors import ConfigError
from hzd_cli.io.artifact import sha256_of
from hzd_cli.io.config import is_required, load_yaml, resolve, section_of
from hzd_cli.io.path_checks import check_paths
from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import robot_yaml_path
from hzd_cli.pipelines.keys import work_key
from hzd_cli.pipelines.library.families import options_label, varying_options
from hzd_cli.pipelines.stage_options import input_files, plain, reject_reserved
from hzd_cli.pipelines.sweep.config import SweepConfig
from hzd_cli.stages.optimize import OptimizeConfig, with_robot_options
from hzd_cli.stages.output_selection import DEFAULT_OUTPUTS
from hzd_cli.stages.stability import StabilityConfig

#: Keys of the sweep's YAML mapping (the scalars are :class:`SweepConfig`'s, flags win over them).
SWEEP_KEYS = ("base", "axes", "items", "stability", "output", "workers", "scheduler")
#: Options of optimize-phzd that are files (sent to workers as absolute paths).
PATH_OPTIONS = ("subject", "fit")
#: Why an item's options may not set the files it writes.
SET_BY_SWEEP = ("the sweep sets this itself (every item writes into a temporary folder of its worker; the library "
                "is the sweep's output)")


@dataclass(frozen=True)
class SweepItem:
    """One optimize + stability run of a sweep.

    Attributes:
        key: sha256 of its resolved options, input file hashes and the package version.
        options: Its resolved optimize-phzd options (paths as given, without ``output``).
        stability: Its stability options (without ``gait`` and ``output``).
        label: Short label from the options that vary over the sweep.
    """

    key: str
    options: dict[str, Any]
    stability: dict[str, Any]
    label: str

    def task(self) -> dict[str, Any]:
        """What a worker gets: plain values, files as absolute paths (a worker may run elsewhere)."""
        run = {k: str(Path(v).resolve()) if k in PATH_OPTIONS and v is not None else v for k, v in self.options.items()}
        if Path(str(run["robot"])).suffix:
            run["robot"] = str(Path(run["robot"]).resolve())
        return {"key": self.key, "options": self.options, "run_options": run, "stability": self.stability}


@dataclass
class SweepPlan:
    """Every item of a sweep, resolved and keyed before anything runs."""

    items: list[SweepItem]
    resolved: dict[str, Any]
    inputs: dict[str, Path]
    output: Path


def plan_sweep(config: SweepConfig) -> tuple[SweepConfig, SweepPlan]:
    """Read and check the YAML, expand the axes into items and key them.

    Raises:
        ConfigError: the YAML or a flag is wrong (naming the file and key); nothing runs then.
    """
    file = Path(config.config)
    values, prefix = section_of(load_yaml(file), "sweep", file)
    config = _sweep_options(config, values, file, prefix)
    base, base_stability = _base(values.get("base"), file, prefix)
    given = {"verify": False, **base_stability, **_mapping(values, "stability", file, prefix)}
    stability = _checked(StabilityConfig, given, file, f"{prefix}stability.", reserved=("gait", "output"))
    stability = _resolved(StabilityConfig, stability, {"gait": Path(".")}, ("gait", "output"))
    items, inputs = _keyed_items(_expand(values, base, file, prefix), stability, file, prefix)
    output = config.output or Path("out") / "sweep" / f"{file.stem}.h5"
    check_paths(dataclasses.replace(config, output=output), "sweep", [(f"input {p}", Path(p)) for p in inputs])
    resolved = {"base": plain(base), "axes": values.get("axes") or {}, "items": values.get("items") or [],
                "stability": stability, "output": str(output), "workers": config.workers,
                "scheduler": config.scheduler, "count": len(items)}
    return dataclasses.replace(config, output=output), SweepPlan(items, resolved, inputs, output)


def item_key(options: dict[str, Any], stability: dict[str, Any], hashes: dict[str, str]) -> str:
    """sha256 of an item's resolved options, its input files' sha256 and the package version."""
    return work_key({"optimize": plain(options), "stability": stability, "inputs": hashes})


def _sweep_options(config: SweepConfig, values: dict[str, Any], file: Path, prefix: str) -> SweepConfig:
    """The sweep's own options: the YAML's scalars, the flags winning over them."""
    unknown = [k for k in values if k not in SWEEP_KEYS]
    if unknown:
        raise ConfigError(f"unknown key; a sweep's keys are: {', '.join(SWEEP_KEYS)}", file=file,
                          key=f"{prefix}{unknown[0]}")
    given = {f.name: getattr(config, f.name) for f in dataclasses.fields(config) if getattr(config, f.name) is not None}
    config = resolve(SweepConfig, file_values={k: values[k] for k in ("output", "workers", "scheduler") if k in values},
                     file=file, prefix=prefix, flags=given)
    if config.scheduler and config.workers:
        raise ConfigError("--workers sizes the local cluster; a scheduler given by address has its own workers",
                          key="--workers", hint="leave out --workers (or --scheduler)")
    return config


def _keyed_items(option_sets: list[dict[str, Any]], stability: dict[str, Any], file: Path,
                 prefix: str) -> tuple[list[SweepItem], dict[str, Path]]:
    """The items of the option sets, keyed (an item listed twice runs once), and every file they read."""
    hashes: dict[Path, str] = {}
    items, inputs = [], {}
    names = varying_options(option_sets, exclude=())
    for options in option_sets:
        if "subject" not in options:
            raise ConfigError("an item has no subject: give one in 'base' or as an axis", file=file,
                              key=f"{prefix}axes.subject")
        options = _with_outputs(_resolved(OptimizeConfig, options, {}, ("output",)))
        files = input_files(OptimizeConfig(**options), ("output",))
        inputs |= {str(p): p for p in files}
        for p in files:
            if p not in hashes:
                hashes[p] = _hash(p, file)
        key = item_key(options, stability, {str(p): hashes[p] for p in files})
        items.append(SweepItem(key, plain(options), stability, options_label(options, names)))
    return list({item.key: item for item in items}.values()), inputs


def _base(base: Any, file: Path, prefix: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The base experiment's optimize-phzd options and stability options."""
    if base is None:
        return {}, {}
    if isinstance(base, str):
        path = Path(base)
        data = load_yaml(path)
        optimize, sub = section_of(data, "optimize-phzd", path)
        stability = section_of(data, "stability", path)[0] if sub else {}
        return _checked(OptimizeConfig, optimize, path, sub, reserved=("output",)), stability
    if not isinstance(base, dict):
        raise ConfigError("'base' is a mapping of optimize-phzd options or a YAML file", file=file,
                          key=f"{prefix}base")
    return _checked(OptimizeConfig, base, file, f"{prefix}base.", reserved=("output",)), {}


def _expand(values: dict[str, Any], base: dict[str, Any], file: Path, prefix: str) -> list[dict[str, Any]]:
    """Option sets of the items: the base with the product of the axes, then the explicit items."""
    axes = _mapping(values, "axes", file, prefix)
    listed = values.get("items") or []
    if not isinstance(listed, list) or not all(isinstance(i, dict) for i in listed):
        raise ConfigError("'items' is a list of mappings of optimize-phzd options", file=file, key=f"{prefix}items")
    if not axes and not listed:
        raise ConfigError("nothing to sweep: give 'axes' (their product is swept) or 'items'", file=file,
                          key=f"{prefix}axes")
    columns = {}
    for name, raw in axes.items():
        raw = raw if isinstance(raw, list) else [raw]
        if not raw:
            raise ConfigError("an axis needs at least one value", file=file, key=f"{prefix}axes.{name}")
        checked = [_checked(OptimizeConfig, {name: v}, file, f"{prefix}axes.", reserved=("output",)) for v in raw]
        columns[next(iter(checked[0]))] = [next(iter(c.values())) for c in checked]
    sets = [base | dict(zip(columns, combo)) for combo in itertools.product(*columns.values())] if axes else []
    sets += [base | _checked(OptimizeConfig, item, file, f"{prefix}items[{k}].", reserved=("output",))
             for k, item in enumerate(listed)]
    return sets


def _mapping(values: dict[str, Any], name: str, file: Path, prefix: str) -> dict[str, Any]:
    value = values.get(name) or {}
    if not isinstance(value, dict):
        raise ConfigError("must be a mapping", file=file, key=f"{prefix}{name}")
    return value


def _checked(cls: type, values: dict[str, Any], file: Path, where: str, reserved: tuple[str, ...]) -> dict[str, Any]:
    """The given options of a stage's dataclass, typed and checked (errors name the file and key)."""
    reject_reserved(values, dict.fromkeys(reserved, SET_BY_SWEEP), file, where)
    names = [str(k).replace("-", "_") for k in values]
    # required options not given here (a subject from another axis, the gait) get a stand-in file
    stand_ins = {f.name: Path(".") for f in dataclasses.fields(cls) if f.name not in names and is_required(f)}
    config = resolve(cls, file_values=values, file=file, prefix=where, flags=stand_ins)
    return {name: getattr(config, name) for name in names}


def _resolved(cls: type, options: dict[str, Any], placeholders: dict[str, Any],
              drop: tuple[str, ...]) -> dict[str, Any]:
    """Every option of a stage (defaults filled in) but those the sweep sets itself."""
    config = cls(**placeholders, **options)
    return {f.name: getattr(config, f.name) for f in dataclasses.fields(cls) if f.name not in drop}


def _with_outputs(options: dict[str, Any]) -> dict[str, Any]:
    """The outputs as ``hzd optimize`` resolves them (the robot YAML's, :func:`with_robot_options`,
    else :data:`DEFAULT_OUTPUTS`), so that the library records the combination each item used."""
    description = load_robot_description(robot_yaml_path(options["robot"]))
    resolved = with_robot_options(OptimizeConfig(**options), description).outputs
    return {**options, "outputs": resolved or DEFAULT_OUTPUTS}


def _hash(path: Path, file: Path) -> str:
    """sha256 of an item's input file; a missing one stops the sweep before anything runs."""
    if not path.is_file():
        raise ConfigError(f"an item's input file does not exist: {path}", file=file,
                          hint="paths are relative to the folder hzd runs in (the repository root)")
    return sha256_of(path)

