"""Stage ``figures``: the papers' figures from any artifact of hzd (``hzd plot``).

Dispatches on the artifact's kind:

* ``fit``: human data and the fitted walking functions per output (Ames Fig. 3), with
  +-1 SD of the joint-angle outputs when the subject file is still the one fitted;
* ``optimize``: the PHZD-constrained walking functions against the human data (Fig. 5);
* ``simulate``: actual vs desired outputs over the first and the last step against the
  human data (Fig. 6 left), phase portraits (Fig. 6 right), tiles of the last step
  (Fig. 6 bottom), torques and normal forces over the last step; ``--gif`` adds an
  animation of all steps;
* ``stability``: the Poincare eigenvalues (Fig. 7 (a)).

Each figure is a plain function of arrays in ``figures_*.py``; this module only reads
the artifact and hands the arrays over.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hzd_cli.errors import ArtifactError, ConfigError, HzdError
from hzd_cli.io.artifact import artifact_inputs, read_artifact, read_strings, sha256_of
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.io.subject_csv import read_subject_csv
from hzd_cli.model.outputs.human_outputs import HumanOutputs
from hzd_cli.stages.figures.outputs import angle_sd, plot_output_fits
from hzd_cli.stages.figures.plot_config import FiguresConfig
from hzd_cli.stages.figures.simulation import (
    plot_com_paths,
    plot_phase_portraits,
    plot_torques_forces,
    plot_tracking,
)
from hzd_cli.stages.figures.stability import plot_eigenvalues
from hzd_cli.stages.figures.stick import Link, plot_stick_tiles, stick_links, write_gif
from hzd_cli.stages.figures.walk import Walk, read_walk


@dataclass
class FiguresResult:
    """The figures written for one artifact."""

    artifact: Path
    kind: str
    files: list[Path]
    notes: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        return {"stage": "figures", "artifact": str(self.artifact), "kind": self.kind,
                "files": [str(f) for f in self.files], "notes": self.notes}

    def report(self) -> str:
        return "\n".join([f"{f}  ({f.stat().st_size / 1024:.0f} KiB)" for f in self.files] + self.notes)


def recorded_sd(record: dict[str, str] | None, names: list[str], t: np.ndarray) -> dict[str, np.ndarray] | None:
    """SDs of the joint-angle outputs from the subject file an artifact recorded, if that file
    still exists with the recorded sha256 (else the SDs may belong to other data)."""
    if not record or not Path(record["path"]).is_file():
        return None
    if record.get("sha256") and sha256_of(record["path"]) != record["sha256"]:
        return None
    try:
        subject = read_subject_csv(record["path"])
    except HzdError:
        return None
    return angle_sd(subject, names) if len(subject.t) == len(t) else None


def fit_figures(path: Path, folder: Path, config: FiguresConfig) -> list[Path]:
    """Human data and CWF fits of a ``fit`` artifact."""
    with read_artifact(path, "fit") as h5:
        names = read_strings(h5["order"])
        t = h5["t"][()]
        data = {n: h5[f"outputs/{n}/data"][()] for n in names}
        fits = {n: h5[f"outputs/{n}/fit"][()] for n in names}
        cor = {n: float(h5[f"outputs/{n}"].attrs["correlation"]) for n in names}
        functions = {str(h5[f"outputs/{n}"].attrs["function"]) for n in names} - {"linear"}
        sd = recorded_sd(artifact_inputs(h5).get("subject"), names, t)
        name = str(h5.attrs["subject"])
    label = " / ".join(sorted(f.upper() for f in functions)) + " fit" if functions else "fit"
    return [plot_output_fits(folder / "fit_outputs.png", t, data, fits, cor, sd=sd, curve_label=label,
                             title=f"{name}: human outputs and walking-function fits (Ames Fig. 3)",
                             dpi=config.dpi)]


def optimize_figures(path: Path, folder: Path, config: FiguresConfig) -> list[Path]:
    """The PHZD-constrained walking functions of an ``optimize`` artifact vs the human data."""
    with read_artifact(path, "optimize") as h5:
        if "human" not in h5 and "curves/com_x_slip" in h5:
            c = {k: h5[f"curves/{k}"][()] for k in ("step_com_x", "step_com_z", "com_x_slip", "com_z_slip")}
            title = f"{path.name}: centre of mass over a step, robot and SLIP (Zhao Fig. 11d)"
            return [plot_com_paths(folder / "optimize_com_paths.png", (c["step_com_x"], c["step_com_z"]),
                                   (c["com_x_slip"], c["com_z_slip"]), title=title, dpi=config.dpi)]
        spec = GaitSpec.from_dict(yaml.safe_load(str(h5.attrs["gait_yaml"])), path)
        gait = spec.gait
        names = [gait.velocity_output, *gait.outputs]
        t = h5["human/t"][()]
        data = {n: h5[f"human/{n}/data"][()] for n in names}
        cor = {n: float(h5[f"human/{n}"].attrs["correlation"]) for n in names}
        sd = recorded_sd(artifact_inputs(h5).get("subject"), names, t)
        title = (f"{h5.attrs['subject']}, outputs {h5.attrs['combination']}: PHZD-constrained walking functions "
                 f"vs human data\n(Ames Fig. 5; cost (11) {float(h5.attrs['cost']):.4f})")
    curves = {gait.velocity_output: gait.v_hip * t} | {n: gait.function(n).value(t, gait.params[n])
                                                        for n in gait.outputs}
    return [plot_output_fits(folder / "optimize_outputs.png", t, data, curves, cor, sd=sd,
                             curve_label="PHZD walking function", title=title, dpi=config.dpi)]


def stability_figures(path: Path, folder: Path, config: FiguresConfig) -> list[Path]:
    """Eigenvalues of a ``stability`` artifact."""
    with read_artifact(path, "stability") as h5:
        eigenvalues = h5["eigenvalues"][()]
        stable = bool(h5.attrs["stable"])
    verdict = r"stable (all $|\lambda| < 1$)" if stable else r"UNSTABLE (some $|\lambda| \geq 1$)"
    return [plot_eigenvalues(folder / "stability_eigenvalues.png", eigenvalues, dpi=config.dpi,
                             title=f"{path.name}: eigenvalues of the Poincare map, {verdict} (Ames Fig. 7 (a))")]


def human_of(spec: GaitSpec, names: list[str]) -> tuple[np.ndarray, np.ndarray] | None:
    """(t^H, samples (K, p)) of a gait's subject file in the columns ``names``, if it can be read."""
    if spec.subject is None or not Path(spec.subject).is_file():
        return None
    try:
        human = HumanOutputs.of_subject(read_subject_csv(spec.subject), tuple(names))
    except (HzdError, KeyError):
        return None
    return human.t, np.column_stack([human.y[n] for n in names])


#: Frame rate of the GIF [1/s] (a common video rate; GIF delays are whole hundredths of a second)
#: and its most frames, beyond which a long walk plays at a lower rate; always in real time.
GIF_FPS, GIF_FRAMES = 25.0, 100


def simulate_figures(path: Path, folder: Path, config: FiguresConfig) -> list[Path]:
    """Outputs, phase portraits, tiles, torques and forces (and the GIF) of a ``simulate`` artifact."""
    walk = read_walk(path)
    first, last = walk.steps[0], walk.steps[-1]
    name = f"{walk.spec.robot.robot} ({walk.spec.actuation} actuation), {path.name}, {len(walk.steps)} steps"
    runs = {f"step {first + 1}": walk.run(first)} | ({f"step {last + 1}": walk.run(last)} if last != first else {})
    human = human_of(walk.spec, walk.names)
    files = [plot_tracking(folder / "simulate_outputs.png", walk.names, runs, human=human, dpi=config.dpi,
                           title=f"{name}\nactual and desired outputs" + (" vs human data" if human else "")
                                 + " (Ames Fig. 6)"),
             plot_phase_portraits(folder / "simulate_phase.png", walk.coordinate_labels,
                                  [s.angle for s in walk.segments], [s.rate for s in walk.segments],
                                  [s.step for s in walk.segments], dpi=config.dpi,
                                  title=f"{name}\nphase portraits; impacts dotted (Ames Fig. 6)")]
    links = stick_links(walk.robot.description)
    times, frames, _ = walk.frames(10, last)
    files.append(plot_stick_tiles(folder / "simulate_tiles.png", times, frames, links, dpi=config.dpi,
                                  title=f"{name}: tiles of step {last + 1}"))
    files.append(plot_torques_forces(folder / "simulate_torques.png", walk.time(last), walk.channels(last, "torque"),
                                     walk.channels(last, "normal"), limits=walk.limits(),
                                     domains=walk.domain_starts(last), dpi=config.dpi,
                                     title=f"{name}\ntorques and normal contact forces over step {last + 1}"))
    if config.gif:
        files.append(animate(walk, folder / "simulate_walk.gif", links, min(config.dpi, 100)))
    return files


def animate(walk: Walk, path: Path, links: list[Link], dpi: int) -> Path:
    """The GIF of all steps of a walk, in real time: GIF_FPS frames per second, at most GIF_FRAMES."""
    duration = max(float(walk.segments[-1].t[-1] - walk.segments[0].t[0]), 1e-3)
    times, frames, steps = walk.frames(int(np.clip(np.ceil(GIF_FPS * duration), 2, GIF_FRAMES)))
    return write_gif(path, times, frames, links, steps=steps, fps=times.size / duration, dpi=dpi,
                     title=f"{walk.spec.robot.robot}: {len(walk.steps)} steps")


#: Artifact kind -> function writing its figures into a folder.
FIGURES: dict[str, Callable[[Path, Path, FiguresConfig], list[Path]]] = {
    "fit": fit_figures, "optimize": optimize_figures, "simulate": simulate_figures, "stability": stability_figures}


def run_figures(config: FiguresConfig) -> FiguresResult:
    """The ``figures`` stage: check the artifact's kind, then write its figures."""
    if not 20 <= config.dpi <= 1200:
        raise ConfigError(f"{config.dpi} is not a usable resolution; use 20 to 1200 dots per inch", key="dpi")
    path = Path(config.artifact)
    with read_artifact(path, tuple(FIGURES)) as h5:
        kind = str(h5.attrs["hzd_kind"])
    folder = config.output or Path("out") / "figures" / path.stem
    notes = []
    if config.gif and kind != "simulate":
        notes.append(f"note: --gif animates 'simulate' artifacts; {path} is of kind '{kind}', no GIF written")
    try:
        files = FIGURES[kind](path, folder, config)
    except KeyError as error:  # h5py: a dataset or attribute docs/artifacts.md promises is missing
        raise ArtifactError(f"'{kind}' artifact without data it should hold ({error.args[0]}): damaged or not "
                            "written by hzd", file=path,
                            hint=f"re-run the stage that wrote it ('hzd {kind}')") from error
    return FiguresResult(path, kind, files, notes)
