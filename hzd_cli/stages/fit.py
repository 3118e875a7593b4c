"""Stage ``fit-human``: canonical walking functions fitted to a subject's outputs.

Ames (10)-(12): each output's walking function (v t for the velocity-modulating
outputs, the CWF (9) or the ECWF of Zhao (26) for the others) minimizes the weighted
sum of squared residuals (11). Prints a table like Ames Table 1 and writes a ``fit``
artifact (schema in docs/artifacts.md).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from hzd_cli.errors import ConfigError, InputDataError
from hzd_cli.human.subject import Subject
from hzd_cli.io.artifact import (
    artifact_inputs,
    read_artifact,
    read_strings,
    write_artifact,
)
from hzd_cli.io.config import as_dict
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.outputs.human_fit import fit_outputs, function_for
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.model.outputs.walking_functions import walking_function
from hzd_cli.stages.fit_config import FitConfig
from hzd_cli.stages.output_selection import selected_outputs


@dataclass
class OutputFit:
    """Fit of one output: walking function, parameters, cost term and correlation."""

    name: str
    function: str
    params: np.ndarray
    weight: float
    cost: float
    correlation: float


@dataclass
class FitResult:
    """Result of ``hzd fit``: one :class:`OutputFit` per output plus the data.

    Attributes:
        subject: Subject name.
        subject_file: Path of the subject file.
        t: Sample times, shape (K,), [s].
        data: Output name -> human samples (K,).
        fits: Output name -> fit, in the order fitted.
        seconds: Wall-clock time of the fit [s].
        artifact: Path of the written artifact.
    """

    subject: str
    subject_file: Path
    t: np.ndarray
    data: dict[str, np.ndarray]
    fits: dict[str, OutputFit]
    seconds: float
    artifact: Path | None = None

    @property
    def cost(self) -> float:
        """Total cost (11) over the fitted outputs."""
        return sum(f.cost for f in self.fits.values())

    def params(self) -> dict[str, np.ndarray]:
        return {n: f.params for n, f in self.fits.items()}

    def curve(self, name: str, t: np.ndarray | None = None) -> np.ndarray:
        """The fitted walking function of one output at times t (default: the samples)."""
        f = self.fits[name]
        return walking_function(f.function).value(self.t if t is None else t, f.params)

    def summary(self) -> dict[str, Any]:
        return {"stage": "fit-human", "subject": self.subject, "cost": self.cost, "seconds": self.seconds,
                "artifact": str(self.artifact) if self.artifact else None,
                "outputs": {n: {"function": f.function, "params": f.params.tolist(), "cost": f.cost,
                                "correlation": f.correlation} for n, f in self.fits.items()}}

    def report(self) -> str:
        head = (f"{self.subject} ({self.subject_file}): {len(self.fits)} outputs over {self.t[-1]:.3f} s, "
                f"{len(self.t)} samples; total cost (11) {self.cost:.4f}; {self.seconds:.2f} s")
        rows = [f"{'output':<11}{'function':<9}{'v / a1..':>10}" + "".join(f"{'':>9}" for _ in range(6))
                + f"{'cost':>9}{'cor.':>9}"]
        for f in self.fits.values():
            cells = "".join(f"{p:9.4f}" for p in f.params).ljust(9 * 7)
            rows.append(f"{f.name:<11}{f.function:<9} {cells}{f.cost:9.4f}{f.correlation:9.4f}")
        tail = f"artifact: {self.artifact}" if self.artifact else ""
        return "\n".join([head, *rows, tail]).rstrip()

    def write(self, path: Path, config: dict[str, Any], inputs: dict[str, Path]) -> None:
        """Write the ``fit`` artifact (atomically)."""
        with write_artifact(path, "fit", config=config, inputs=inputs) as h5:
            h5.attrs["subject"] = self.subject
            h5.attrs["seconds"] = self.seconds
            h5.create_dataset("t", data=self.t)
            for f in self.fits.values():
                g = h5.create_group(f"outputs/{f.name}")
                g.attrs["function"] = f.function
                g.attrs["weight"] = f.weight
                g.attrs["cost"] = f.cost
                g.attrs["correlation"] = f.correlation
                g.create_dataset("params", data=f.params)
                g.create_dataset("param_names", data=list(walking_function(f.function).param_names),
                                 dtype=h5py.string_dtype())
                g.create_dataset("data", data=self.data[f.name])
                g.create_dataset("fit", data=self.curve(f.name))
            h5.create_dataset("order", data=list(self.fits), dtype=h5py.string_dtype())

    @classmethod
    def read(cls, path: Path) -> "FitResult":
        """Read a ``fit`` artifact (kind and schema checked)."""
        with read_artifact(path, "fit") as h5:
            fits, data = {}, {}
            for name in read_strings(h5["order"]):
                g = h5[f"outputs/{name}"]
                fits[name] = OutputFit(name, str(g.attrs["function"]), g["params"][()], float(g.attrs["weight"]),
                                       float(g.attrs["cost"]), float(g.attrs["correlation"]))
                data[name] = g["data"][()]
            subject_file = Path(artifact_inputs(h5)["subject"]["path"])
            return cls(str(h5.attrs["subject"]), subject_file, h5["t"][()], data, fits,
                       float(h5.attrs["seconds"]), Path(path))


def fit_subject(subject: Subject, names: tuple[str, ...], function: str, *, seed: int = 0,
                starts: int = 8) -> FitResult:
    """Fit the walking functions of ``names`` to a subject's step (Ames (12))."""
    start = time.perf_counter()
    data = HumanOutputs.of_subject(subject, names)
    for name in names:
        fn = function_for(name, function)
        if len(data.t) <= fn.n_params:
            raise InputDataError(f"{len(data.t)} samples cannot determine the {fn.n_params} parameters of the "
                                 f"{fn.name} for '{name}'", file=subject.path or "<subject>",
                                 hint="use a subject file with more samples per step")
    fits: dict[str, OutputFit] = {}
    for name, result in fit_outputs(data, names, function, seed=seed, starts=starts).items():
        fn = function_for(name, function)
        fits[name] = OutputFit(name, fn.name, result.params, data.weight[name],
                               data.output_cost(name, fn, result.params),
                               data.correlation(name, fn, result.params))
    return FitResult(subject.name, subject.path or Path("<memory>"), data.t, data.y, fits,
                     time.perf_counter() - start)


def run_fit(config: FitConfig) -> FitResult:
    """The ``fit-human`` stage: read the subject, fit, write the artifact."""
    names = selected_outputs(config.outputs)
    if config.starts < 1:
        raise ConfigError("must be at least 1", key="starts")
    subject = read_subject_csv(config.subject)
    result = fit_subject(subject, names, config.function, seed=config.seed, starts=config.starts)
    path = config.output or Path("out") / f"{Path(config.subject).stem}.fit.h5"
    result.write(path, as_dict(config), {"subject": config.subject})
    result.artifact = path
    return result
