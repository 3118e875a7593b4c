"""The table of bad inputs the fuzz suite (tests/cli/test_bad_inputs.py) gives every command.

Each :class:`Case` is a command line run in a copy of the :func:`make_workspace` folder
(relative paths), in one of the classes of issue 20: ``destroy`` (an output that is an
input), ``integrity`` (a damaged or unverifiable artifact), ``numbers`` (a number out of
its declared range, NaN or inf, as a flag, in YAML, in a gait, subject or run file),
``files`` (files that are not what they claim, unwritable or over-long outputs) and
``configs`` (alias bombs, a key twice). Every case must fail before any computation.
"""

from __future__ import annotations

import dataclasses
import shutil
import typing
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

from hzd_cli.io.artifact import write_artifact
from hzd_cli.io.checksums import CHECKSUMS_ATTR
from hzd_cli.io.option_ranges import RANGES
from hzd_cli.pipelines.library.command import LibraryConfig
from hzd_cli.pipelines.reproduce.papers import ReproduceConfig
from hzd_cli.stages.export import ExportConfig
from hzd_cli.stages.figures.plot import FiguresConfig
from hzd_cli.stages.fit import FitConfig
from hzd_cli.stages.optimize import OptimizeConfig
from hzd_cli.stages.prepare_data import PrepareDataConfig
from hzd_cli.stages.simulate import SimulateConfig
from hzd_cli.stages.slip_gait import SlipConfig
from hzd_cli.stages.stability import StabilityConfig
from hzd_cli.stages.validate import ValidateConfig
from tests.support.paths import REPO

CLASSES = ("destroy", "integrity", "numbers", "files", "configs")


@dataclass(frozen=True)
class Case:
    """One bad command line: its class, the arguments and a text its error must contain."""

    kind: str
    args: tuple[str, ...]
    expect: str

    @property
    def id(self) -> str:
        return f"{self.kind}:{' '.join(self.args)}"[:120]


#: Each stage command: its config class, YAML section and a command line with good inputs.
COMMANDS: dict[str, tuple[type, str, tuple[str, ...]]] = {
    "prepare-data": (PrepareDataConfig, "prepare-data", ("prepare-data", "t.txt", "-o", "new.csv")),
    "fit": (FitConfig, "fit-human", ("fit", "s.csv", "-o", "new.h5")),
    "optimize": (OptimizeConfig, "optimize-phzd", ("optimize", "--subject", "s.csv", "-o", "new.h5")),
    "simulate": (SimulateConfig, "simulate", ("simulate", "g.yaml", "-o", "new.h5")),
    "stability": (StabilityConfig, "stability", ("stability", "g.yaml", "-o", "new.h5")),
    "export-trajectory": (ExportConfig, "export-trajectory", ("export-trajectory", "g.yaml", "-o", "new.h5")),
    "plot": (FiguresConfig, "figures", ("plot", "optimize.h5", "-o", "figs")),
    "validate": (ValidateConfig, "validate", ("validate", "trajectory.h5", "-o", "new.h5")),
    "slip": (SlipConfig, "slip", ("slip", "-o", "new.h5")),
    "library": (LibraryConfig, "library", ("library", "library.h5", "-o", "pick")),
    "reproduce": (ReproduceConfig, "reproduce", ("reproduce", "ames2011", "-o", "rep")),
}

#: Artifact kinds written into the workspace (each also damaged in three ways).
KINDS = ("optimize", "fit", "simulate", "stability", "trajectory", "library")
VALUES = np.linspace(0.0, 1.0, 2000)
NOTE = "written for the fuzz suite of hzd; " * 8
BOMB = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 10) + "]\n" for i in range(8))


def _artifact(path: Path, kind: str) -> None:
    with write_artifact(path, kind, config={"fuzz": True}) as h5:
        h5.create_dataset("values", data=VALUES)
        h5.attrs["note"] = NOTE


def _replace(path: Path, old: bytes, new: bytes) -> None:
    data = path.read_bytes()
    at = data.index(old)
    path.write_bytes(data[:at] + new + data[at + len(old):])


def make_workspace(folder: Path) -> Path:
    """The files the cases name: good inputs, damaged artifacts, files that are not what they claim."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(REPO / "data" / "subject1.csv", folder / "s.csv")
    shutil.copy(REPO / "configs" / "ames2011_table2_s2_gait.yaml", folder / "g.yaml")
    (folder / "t.txt").write_text("a marker trial (its content is never read: every case fails before)\n")
    (folder / "f.txt").write_text("a force file\n")
    (folder / "w.trc").write_text("PathFileType\t4\t(X/Y/Z)\tw.trc\n")
    (folder / "c.yaml").write_text("{}\n")
    (folder / "dir").mkdir()
    (folder / "link.csv").symlink_to("s.csv")
    for kind in KINDS:
        _artifact(folder / f"{kind}.h5", kind)
        for damage in ("data", "attr", "old"):
            shutil.copy(folder / f"{kind}.h5", folder / f"{damage}-{kind}.h5")
        _replace(folder / f"data-{kind}.h5", VALUES[1000:1001].tobytes(), np.array([9.0]).tobytes())
        _replace(folder / f"attr-{kind}.h5", b"fuzz suite", b"fuzz SUITE")
        with h5py.File(folder / f"old-{kind}.h5", "r+") as h5:
            del h5.attrs[CHECKSUMS_ATTR]
    data = (folder / "optimize.h5").read_bytes()
    (folder / "half.h5").write_bytes(data[:len(data) // 2])
    (folder / "noise.h5").write_bytes(np.random.default_rng(0).bytes(4096))
    for name in ("bin.yaml", "bin.csv", "bin.trc", "bin.txt"):
        (folder / name).write_bytes(b"\x00\x01\x02binary\xff" * 64)
    for name in ("latin.yaml", "latin.csv", "latin.trc", "latin.txt"):
        (folder / name).write_bytes("caf\u00e9: 1\n".encode("latin-1"))
    (folder / "bomb.yaml").write_text(BOMB)
    (folder / "dup.yaml").write_text("starts: 1\nseed: 2\nstarts: 3\n")
    (folder / "run.yaml").write_text("fit-human:\n  subject: s.csv\n")
    (folder / "sweep.yaml").write_text("sweep:\n  base: {subject: s.csv, starts: 1}\n  axes: {speed: [1.0]}\n")
    (folder / "notraj.yaml").write_text("samples: {t: [0.0, 0.1]}\nstep_time: 0.1\n")
    (folder / "nan-traj.csv").write_text("t [s],tau,q1 [rad],q1_vel [rad/s],u1_torque [N m]\n0,0,0,0,0\n"
                                         "0.1,nan,0,0,0\n")
    subject = (folder / "s.csv").read_text().splitlines()
    header = next(k for k, line in enumerate(subject) if not line.startswith("#"))
    row = subject[header + 5].split(",")
    for bad in ("nan", "inf"):
        lines = list(subject)
        lines[header + 5] = ",".join([row[0], bad, *row[2:]])
        (folder / f"{bad}.csv").write_text("\n".join(lines) + "\n")
    gait = (folder / "g.yaml").read_text()
    for name, old, new in (("nan-eps", "epsilon: 20", "epsilon: .nan"), ("inf-v", "v_hip: 0.9812", "v_hip: .inf"),
                           ("zero-eps", "epsilon: 20", "epsilon: 0"), ("neg-v", "v_hip: 0.9812", "v_hip: -1"),
                           ("nan-param", "[0.0731,", "[.nan,"), ("dup-key", "epsilon: 20", "epsilon: 20\nepsilon: 30")):
        (folder / f"{name}.yaml").write_text(gait.replace(old, new, 1))
    return folder


def _numeric_fields(cls: type) -> list[dataclasses.Field]:
    hints = typing.get_type_hints(cls)
    return [f for f in dataclasses.fields(cls) if {int, float} & ({hints[f.name]} | set(typing.get_args(hints[f.name])))]


def _is_int(cls: type, fld: dataclasses.Field) -> bool:
    hint = typing.get_type_hints(cls)[fld.name]
    return int in ({hint} | set(typing.get_args(hint)))


def bad_values(cls: type, fld: dataclasses.Field) -> list[str]:
    """Values just outside the option's range (and NaN, -inf for a float), as the command line gives them."""
    allowed = RANGES[fld.name]
    integer = _is_int(cls, fld)
    values = []
    if allowed.low is not None:
        values.append(allowed.low if allowed.low_open else allowed.low - (1 if integer else abs(allowed.low) * 1e-3 or 1e-9))
    if allowed.high is not None:
        values.append(allowed.high if allowed.high_open else allowed.high + (1 if integer else abs(allowed.high) * 1e-3))
    text = [str(int(v)) if integer else repr(float(v)) for v in values]
    return text + ([] if integer else ["nan", "-inf"])


def _number_cases() -> list[Case]:
    cases = []
    for name, (cls, section, base) in COMMANDS.items():
        for fld in _numeric_fields(cls):
            flag = "--" + fld.name.replace("_", "-")
            values = bad_values(cls, fld)
            cases += [Case("numbers", (*base, flag, v), fld.name.replace("_", "-")) for v in values]
            yaml_value = values[0] if values[0] != "nan" else ".nan"
            cases.append(Case("numbers", (*base, "--config", f"@{section}:{fld.name}={yaml_value}"),
                              fld.name.replace("_", "-")))
    cases += [Case("numbers", ("simulate", "g.yaml", "--perturb", p, "-o", "new.h5"), "perturb")
              for p in ("x_thigh=nan", "q=inf", "q=2", "q=", "=1e-3")]
    cases += [Case("numbers", ("validate", "trajectory.h5", "--scale-link", s), "scale-link")
              for s in ("torso=nan", "torso=0", "torso=inf", "torso")]
    for gait, key in (("nan-eps", "epsilon"), ("inf-v", "v_hip"), ("zero-eps", "epsilon"), ("neg-v", "v_hip"),
                      ("nan-param", "finite")):
        cases += [Case("numbers", (cmd, f"{gait}.yaml", "-o", "new.h5"), key)
                  for cmd in ("simulate", "stability", "export-trajectory")]
    cases += [Case("numbers", ("validate", "nan-traj.csv", "--gait", "g.yaml", "-o", "new.h5"), "not a finite"),
              Case("numbers", ("simulate", "g.yaml", "--controller", "pd", "--trajectory", "nan-traj.csv",
                               "-o", "new.h5"), "not a finite")]
    for bad in ("nan", "inf"):
        cases += [Case("numbers", ("fit", f"{bad}.csv", "-o", "new.h5"), "not finite"),
                  Case("numbers", ("optimize", "--subject", f"{bad}.csv", "-o", "new.h5"), "not finite")]
    cases += [Case("numbers", ("run", "@run:fit-human:starts=0"), "starts"),
              Case("numbers", ("run", "@run:simulate:epsilon=.nan"), "epsilon"),
              Case("numbers", ("sweep", "@sweep:epsilon=0"), "epsilon"),
              Case("numbers", ("sweep", "@sweep:speed=.inf"), "finite"),
              Case("numbers", ("sweep", "sweep.yaml", "--workers", "0"), "workers")]
    return cases


def _destroy_cases() -> list[Case]:
    same = "never writes over its input"
    return [
        Case("destroy", ("fit", "s.csv", "-o", "s.csv"), same),
        Case("destroy", ("fit", "s.csv", "-o", "./s.csv"), same),
        Case("destroy", ("fit", "s.csv", "-o", "dir/../s.csv"), same),
        Case("destroy", ("fit", "s.csv", "-o", "link.csv"), same),
        Case("destroy", ("fit", "link.csv", "-o", "s.csv"), same),
        Case("destroy", ("fit", "s.csv", "--config", "c.yaml", "-o", "c.yaml"), same),
        Case("destroy", ("optimize", "--subject", "s.csv", "-o", "s.csv"), same),
        Case("destroy", ("optimize", "--subject", "s.csv", "--fit", "fit.h5", "-o", "fit.h5"), same),
        Case("destroy", ("optimize", "--subject", "s.csv", "--start", "optimize.h5", "-o", "optimize.h5"), same),
        Case("destroy", ("optimize", "--subject", "s.csv", "--robot", "g.yaml", "-o", "g.yaml"), same),
        Case("destroy", ("simulate", "g.yaml", "-o", "g.yaml"), same),
        Case("destroy", ("simulate", "optimize.h5", "-o", "optimize.h5"), same),
        Case("destroy", ("simulate", "g.yaml", "--trajectory", "trajectory.h5", "-o", "trajectory.h5"), same),
        Case("destroy", ("simulate", "g.yaml", "--config", "c.yaml", "-o", "c.yaml"), same),
        Case("destroy", ("stability", "optimize.h5", "-o", "optimize.h5"), same),
        Case("destroy", ("stability", "g.yaml", "-o", "g.yaml"), same),
        Case("destroy", ("export-trajectory", "optimize.h5", "-o", "optimize.h5"), same),
        Case("destroy", ("export-trajectory", "g.yaml", "--format", "yaml", "-o", "g.yaml"), same),
        Case("destroy", ("export-trajectory", "optimize.h5", "--format", "csv", "-o", "optimize.csv"), same),
        Case("destroy", ("export-trajectory", "g.yaml", "--format", "csv", "-o", "x.h5"), "also written"),
        Case("destroy", ("export-trajectory", "g.yaml", "--format", "yaml", "-o", "x.h5"), "also written"),
        Case("destroy", ("prepare-data", "t.txt", "-o", "t.txt"), same),
        Case("destroy", ("prepare-data", "t.txt", "-o", "new.csv", "--artifact", "t.txt"), same),
        Case("destroy", ("prepare-data", "t.txt", "-o", "new.csv", "--artifact", "new.csv"), "also written"),
        Case("destroy", ("prepare-data", "t.txt", "--forces", "f.txt", "-o", "f.txt"), same),
        Case("destroy", ("prepare-data", "t.txt", "--static", "w.trc", "-o", "new.csv", "--artifact", "w.trc"), same),
        Case("destroy", ("prepare-data", "t.prepare-data.h5", "-o", "t.csv"), same),
        Case("destroy", ("validate", "trajectory.h5", "-o", "trajectory.h5"), same),
        Case("destroy", ("validate", "trajectory.h5", "--video", "trajectory.h5"), same),
        Case("destroy", ("validate", "trajectory.h5", "--reference", "simulate.h5", "-o", "simulate.h5"), same),
        Case("destroy", ("validate", "trajectory.h5", "--gait", "g.yaml", "--video", "g.yaml"), same),
        Case("destroy", ("slip", "--config", "c.yaml", "-o", "c.yaml"), same),
        Case("destroy", ("sweep", "sweep.yaml", "-o", "sweep.yaml"), same),
        Case("destroy", ("sweep", "sweep.yaml", "-o", "s.csv"), same),
        Case("destroy", ("run", "run.yaml", "-o", "run.yaml"), "expected a folder"),
        Case("destroy", ("plot", "optimize.h5", "-o", "optimize.h5"), "expected a folder"),
        Case("destroy", ("library", "library.h5", "-o", "library.h5"), "expected a folder"),
    ]


def _integrity_cases() -> list[Case]:
    readers = {"optimize": [("simulate", "{}", "-o", "new.h5"), ("stability", "{}", "-o", "new.h5"),
                            ("export-trajectory", "{}", "-o", "new.csv", "--format", "csv"),
                            ("plot", "{}", "-o", "figs"),
                            ("optimize", "--subject", "s.csv", "--start", "{}", "-o", "new.h5")],
               "fit": [("optimize", "--subject", "s.csv", "--fit", "{}", "-o", "new.h5"), ("plot", "{}", "-o", "figs")],
               "simulate": [("plot", "{}", "-o", "figs"),
                            ("validate", "trajectory.h5", "--reference", "{}", "-o", "new.h5")],
               "stability": [("plot", "{}", "-o", "figs"), ("simulate", "{}", "-o", "new.h5")],
               "trajectory": [("validate", "{}", "-o", "new.h5"),
                              ("simulate", "g.yaml", "--controller", "pd", "--trajectory", "{}", "-o", "new.h5")],
               "library": [("library", "{}", "-o", "pick")]}
    expect = {"data": "dataset '/values' does not match", "attr": "attribute '@note' does not match",
              "old": "has no checksums"}
    cases = [Case("integrity", tuple(a.format(f"{damage}-{kind}.h5") for a in args), expect[damage])
             for kind, lines in readers.items() for args in lines for damage in ("data", "attr", "old")]
    for name, message in (("half.h5", "not an HDF5 file"), ("noise.h5", "not an HDF5 file"),
                          ("fit.h5", "expected 'optimize'")):
        cases += [Case("integrity", ("simulate", name, "-o", "new.h5"), message),
                  Case("integrity", ("stability", name, "-o", "new.h5"), message),
                  Case("integrity", ("export-trajectory", name, "-o", "new.h5"), message)]
    return cases


def _files_cases() -> list[Case]:
    long = "a" * 300
    cases = []
    for name, (cls, section, base) in COMMANDS.items():
        for bad, message in (("bin.yaml", "binary"), ("latin.yaml", "not UTF-8"), ("dir", "is a folder"),
                             ("missing.yaml", "no such file")):
            cases.append(Case("files", (*base, "--config", bad), message))
    cases += [Case("files", ("fit", bad, "-o", "new.h5"), m) for bad, m in
              (("bin.csv", "binary"), ("latin.csv", "not UTF-8"), ("dir", "is a folder"))]
    cases += [Case("files", ("optimize", "--subject", bad, "-o", "new.h5"), m) for bad, m in
              (("bin.csv", "binary"), ("latin.csv", "not UTF-8"), ("dir", "is a folder"))]
    cases += [Case("files", ("robot", "build", "--subject", bad), m) for bad, m in
              (("bin.csv", "binary"), ("latin.csv", "not UTF-8"), ("dir", "is a folder"))]
    cases += [Case("files", ("prepare-data", bad, "-o", "new.csv"), m) for bad, m in
              (("bin.trc", "binary"), ("latin.trc", "not UTF-8"), ("bin.txt", "binary"), ("latin.txt", "not UTF-8"),
               ("dir", "is a folder"))]
    cases += [Case("files", ("prepare-data", "t.txt", "--forces", "bin.txt", "-o", "new.csv"), "binary"),
              Case("files", ("prepare-data", "t.txt", "--static", "latin.trc", "-o", "new.csv"), "not UTF-8"),
              Case("files", ("prepare-data", "t.txt", "--markers", "bin.yaml", "-o", "new.csv"), "binary")]
    cases += [Case("files", (cmd, bad, "-o", "new.h5"), m) for cmd in ("simulate", "stability", "export-trajectory")
              for bad, m in (("bin.yaml", "binary"), ("latin.yaml", "not UTF-8"), ("dir", "is a folder"))]
    cases += [Case("files", (cmd, bad), m) for cmd in ("run", "sweep")
              for bad, m in (("bin.yaml", "binary"), ("latin.yaml", "not UTF-8"), ("dir", "is a folder"))]
    for base in (("fit", "s.csv"), ("simulate", "g.yaml"), ("slip",), ("stability", "g.yaml"),
                 ("prepare-data", "t.txt"), ("export-trajectory", "g.yaml")):
        cases += [Case("files", (*base, "-o", "dir"), "is a folder, expected a file"),
                  Case("files", (*base, "-o", "s.csv/new.h5"), "is a file, so it cannot hold"),
                  Case("files", (*base, "-o", f"{long}.h5"), "too long"),
                  Case("files", (*base, "-o", "/proc/hzd-fuzz/new.h5"), "cannot write into")]
    for base in (("plot", "optimize.h5"), ("reproduce", "ames2011"), ("robot", "build", "--subject", "s.csv"),
                 ("library", "library.h5"), ("run", "run.yaml")):
        cases += [Case("files", (*base, "-o", "s.csv"), "is a file, expected a folder"),
                  Case("files", (*base, "-o", "s.csv/sub"), "is a file, so it cannot hold"),
                  Case("files", (*base, "-o", long), "too long")]
    cases += [Case("files", ("robot", "show", bad), m) for bad, m in
              (("bin.yaml", "binary"), ("latin.yaml", "not UTF-8"), ("dir", "unknown robot"),
               ("missing.yaml", "no such file"))]
    cases += [Case("files", ("validate", "notraj.yaml", "--gait", "g.yaml", "-o", "new.h5"), "not a trajectory"),
              Case("files", ("simulate", "g.yaml", "--controller", "pd", "--trajectory", "notraj.yaml", "-o", "new.h5"),
                   "not a trajectory"),
              Case("files", ("validate", "trajectory.h5", "--video", "dir"), "is a folder, expected a file"),
              Case("files", ("sweep", "sweep.yaml", "-o", "dir"), "is a folder, expected a file")]
    return cases


def _config_cases() -> list[Case]:
    cases = []
    for name, (cls, section, base) in COMMANDS.items():
        cases += [Case("configs", (*base, "--config", "bomb.yaml"), "aliases expand"),
                  Case("configs", (*base, "--config", "dup.yaml"), "given twice")]
    cases += [Case("configs", (cmd, f), m) for cmd in ("run", "sweep")
              for f, m in (("bomb.yaml", "aliases expand"), ("dup.yaml", "given twice"))]
    cases += [Case("configs", (cmd, "dup-key.yaml", "-o", "new.h5"), "given twice")
              for cmd in ("simulate", "stability", "export-trajectory")]
    return cases


def all_cases() -> list[Case]:
    """Every case of every class."""
    return _destroy_cases() + _integrity_cases() + _number_cases() + _files_cases() + _config_cases()


def written_config(token: str, folder: Path) -> Path:
    """The YAML file a token ``@SECTION:OPTION=VALUE`` (a stage's --config), ``@run:SECTION:OPTION=VALUE``
    or ``@sweep:OPTION=VALUE`` (an axis of sweep.yaml) stands for, written into ``folder``."""
    head, _, value = token[1:].partition("=")
    parts = head.split(":")
    path = folder / "case.yaml"
    if parts[0] == "run":
        sections = {"fit-human": {"subject": "s.csv"}}
        sections.setdefault(parts[1], {})[parts[2]] = value
        path.write_text("".join(f"{name}:\n" + "".join(f"  {k}: {v}\n" for k, v in options.items())
                                for name, options in sections.items()))
    elif parts[0] == "sweep":
        path.write_text(f"sweep:\n  base: {{subject: s.csv, starts: 1}}\n  axes: {{{parts[1]}: [{value}]}}\n")
    else:
        path.write_text(f"{parts[0]}:\n  {parts[1].replace('_', '-')}: {value}\n")
    return path

