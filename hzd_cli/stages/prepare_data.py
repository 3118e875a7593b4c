"""Stage ``prepare-data``: raw motion capture of one subject -> ``data/subjectN.csv``.

Reads one or more marker trials (several are pooled: all their steps are averaged),
optionally their force plates, and writes the subject file (docs/formats.md) and an
HDF5 artifact beside it with every step. The method and its measured accuracy are in
docs/prepare_data.md. Nothing is written unless every trial was processed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hzd_cli.errors import ConfigError
from hzd_cli.human import anthropometry, sources
from hzd_cli.human.filtering import DOUBLE_PASS_CORRECTION, ORDER
from hzd_cli.human.gait_events import REFINE_WINDOW_S
from hzd_cli.human.gap_filling import GapReport
from hzd_cli.human.plate_events import match_strikes
from hzd_cli.human.steps import AveragedStep, Step, average_steps, event_statistics
from hzd_cli.human.subject import Subject
from hzd_cli.human.trial_analysis import TrialAnalysis, TrialOptions, analyse_trial
from hzd_cli.io.artifact import write_artifact, write_table
from hzd_cli.io.config import as_dict
from hzd_cli.io.lab.marker_map_file import load_marker_map
from hzd_cli.io.lab.static_trial import static_settings
from hzd_cli.io.lab.trial_inputs import TrialSettings, load_trial
from hzd_cli.io.subject_csv import write_subject_csv
from hzd_cli.stages.prepare_data_config import PrepareDataConfig

#: Nominal body mass when none is given, in [kg].
NOMINAL_MASS_KG = 70.0
#: Largest distance between a plate and a marker heel strike counted as the same one, in [s].
MATCH_WINDOW_S = 0.1


@dataclass
class PrepareDataResult:
    """Outcome of one run.

    Attributes:
        config: The resolved configuration.
        subject: The subject written to ``config.output``.
        artifact: Path of the HDF5 artifact.
        trials: The analysis of each trial.
        averaged: The averaged step.
        agreement: Marker minus plate heel-strike time of each matched pair, in frames.
    """

    config: PrepareDataConfig
    subject: Subject
    artifact: Path
    trials: list[TrialAnalysis]
    averaged: AveragedStep
    agreement: np.ndarray

    def summary(self) -> dict[str, Any]:
        """JSON-serializable summary."""
        meta = self.subject.metadata
        keys = ("subject", "steps_averaged", "step_duration_s", "step_duration_sd_s", "walking_speed_m_s",
                "thigh_length_m", "calf_length_m", "height_m", "height_source", "mass_kg", "mass_source",
                "heel_strike_method", "events")
        out = {k: meta[k] for k in keys}
        out.update(output=str(self.config.output), artifact=str(self.artifact),
                   trials=[t.markers.path.name for t in self.trials], plate_agreement=meta.get("plate_agreement"),
                   gaps=meta.get("gaps"))
        return out

    def report(self) -> str:
        """Human-readable table."""
        m = self.subject.metadata
        n, names = m["steps_averaged"], ", ".join(t.markers.path.name for t in self.trials)
        lines = [f"{m['subject']}: {n} step{'s' if n != 1 else ''} from {names}",
                 f"  step duration      {m['step_duration_s']:.3f} +- {m['step_duration_sd_s']:.3f} s",
                 f"  walking speed      {m['walking_speed_m_s']:.3f} m/s",
                 f"  L_t, L_c           {m['thigh_length_m']:.3f} m, {m['calf_length_m']:.3f} m",
                 f"  height, mass       {m['height_m']:.3f} m ({m['height_source']}), "
                 f"{m['mass_kg']:.1f} kg ({m['mass_source']})"]
        for name, e in m["events"].items():
            text = "not found" if e["mean_s"] is None else (f"{e['mean_s']:.3f} +- {e['sd_s']:.3f} s "
                                                            f"({100 * e['mean_fraction']:.0f} % of the step)")
            lines.append(f"  {name:<18} {text}, {e['steps']} steps")
        if "plate_agreement" in m:
            a = m["plate_agreement"]
            lines.append(f"  heel strikes, markers - plates: {a['pairs']} pairs, mean {a['mean_frames']:+.2f} "
                         f"frames, largest |{a['max_abs_frames']:.2f}| frames")
        for trial, g in m.get("gaps", {}).items():
            filled = [f"{what} {', '.join(f'{k} {v}' for k, v in g[key].items())} frames"
                      for what, key in (("from clusters", "filled_from_cluster"), ("interpolated", "interpolated"))
                      if g[key]]
            lines.append(f"  gaps, {trial}: {g['trimmed_frames'][0]} + {g['trimmed_frames'][1]} frames cut at "
                         f"the ends; filled: {'; '.join(filled) or 'none'}")
        lines.append(f"wrote {self.config.output} and {self.artifact}")
        return "\n".join(lines)


def run_prepare_data(config: PrepareDataConfig) -> PrepareDataResult:
    """Run the stage (see module docstring)."""
    _check_config(config)
    options = TrialOptions(config.cutoff_hz, config.samples, config.heel_strike, config.force_threshold,
                           config.toe_clearance, config.foot_rate_threshold)
    settings = static_settings(config.static, load_marker_map(config.markers), config.max_gap,
                               config.vertical_axis, config.angles, _given_lengths(config))
    trials, gaps = [], []
    for index, path in enumerate(config.raw):
        inputs = load_trial(path, _force_file_of(path, config.forces), settings)
        if config.cutoff_hz / DOUBLE_PASS_CORRECTION >= inputs.markers.rate / 2:
            raise ConfigError(f"{config.cutoff_hz:g} Hz is too high for {path.name} at {inputs.markers.rate:g} Hz",
                              key="--cutoff-hz", hint=f"use at most {0.4 * inputs.markers.rate:g} Hz (6 Hz is usual)")
        if config.heel_strike == "forces" and inputs.forces is None:
            raise ConfigError(f"--heel-strike forces needs forces for every trial; none for {path.name}",
                              key="--forces", hint="pass a force file with --forces, or use --heel-strike markers")
        trials.append(analyse_trial(index, inputs.markers, inputs.forces, options, inputs.points))
        gaps.append(inputs.gaps)
    steps = [s for t in trials for s in t.steps]
    averaged = average_steps(steps, config.samples)
    agreement = _plate_agreement(trials)
    subject = Subject(path=config.output, metadata=_metadata(config, settings, trials, steps, agreement, gaps),
                      t=averaged.t, angles=averaged.mean, sd=averaged.sd)
    artifact = config.artifact or config.output.with_name(f"{config.output.stem}.prepare-data.h5")
    _write(config, artifact, subject, trials, averaged)
    return PrepareDataResult(config, subject, artifact, trials, averaged, agreement)


def _check_config(config: PrepareDataConfig) -> None:
    checks = [("raw", bool(config.raw), "give at least one marker trial"),
              ("samples", config.samples >= 2, "must be at least 2"),
              ("cutoff-hz", config.cutoff_hz > 0, "must be positive"),
              ("force-threshold", config.force_threshold > 0, "must be positive"),
              ("toe-clearance", config.toe_clearance > 0, "must be positive"),
              ("foot-rate-threshold", config.foot_rate_threshold > 0, "must be positive"),
              ("mass", config.mass is None or config.mass > 0, "must be positive"),
              ("height", config.height is None or 0.5 < config.height < 2.5, "must be a height in metres"),
              ("max-gap", config.max_gap >= 0, "must be zero or positive"),
              ("thigh-length", config.thigh_length is None or 0.1 < config.thigh_length < 1.5,
               "must be a length in metres"),
              ("calf-length", config.calf_length is None or 0.1 < config.calf_length < 1.5,
               "must be a length in metres"),
              ("calf-length", (config.thigh_length is None) == (config.calf_length is None),
               "give --thigh-length and --calf-length together")]
    for key, ok, message in checks:
        if not ok:
            raise ConfigError(message, key=f"--{key}")
    for f in config.forces:
        if not any(_trial_key(f) == _trial_key(r) for r in config.raw):
            raise ConfigError(f"force file {f} matches no trial", key="--forces",
                              hint="name it like its trial: WBDS01walkO01Cgrf.txt for WBDS01walkO01Cmkr.txt, "
                                   "walk1.forces for walk1.trc")
    if config.artifact is not None and config.artifact.resolve() == config.output.resolve():
        raise ConfigError("the artifact and the output must be different files", key="--artifact")


def _trial_key(path: Path) -> str:
    """Name shared by a trial and its force file: the stem without 'mkr' / 'grf' / '_grf' / '_ik'."""
    return re.sub(r"(mkr|_?grf|_ik)$", "", path.stem, flags=re.IGNORECASE)


def _given_lengths(config: PrepareDataConfig) -> tuple[float, float] | None:
    if config.thigh_length is None or config.calf_length is None:
        return None
    return config.thigh_length, config.calf_length


def _force_file_of(trial: Path, forces: list[Path]) -> Path | None:
    matches = [f for f in forces if _trial_key(f) == _trial_key(trial)]
    return matches[0] if matches else None


def _plate_agreement(trials: list[TrialAnalysis]) -> np.ndarray:
    """Marker minus plate heel-strike time of every matched pair, in frames."""
    differences = [(marker - plate) * t.markers.rate for t in trials if t.forces is not None
                   for _, plate, marker in match_strikes(t.plate_strikes, t.marker_strikes, MATCH_WINDOW_S)]
    return np.array(differences)


def _metadata(config: PrepareDataConfig, settings: TrialSettings, trials: list[TrialAnalysis],
              steps: list[Step], agreement: np.ndarray, gaps: list[GapReport]) -> dict[str, Any]:
    """The metadata block of the subject file."""
    raw = [t.markers.path for t in trials]
    thigh = anthropometry.segment_length([t.points for t in trials], "hip", "knee")
    calf = anthropometry.segment_length([t.points for t in trials], "knee", "ankle")
    durations = np.array([s.duration for s in steps])
    meta: dict[str, Any] = {
        "subject": config.subject_name or config.output.stem,
        "source": sources.source_text(config.source or sources.default_source(raw), raw),
        "licence": sources.licence_text(config.licence or sources.default_licence(raw)),
        "walking_speed_m_s": round(float(np.mean([s.speed for s in steps])), 4),
        "thigh_length_m": round(thigh, 4),
        "calf_length_m": round(calf, 4),
        "height_m": round(config.height or anthropometry.estimated_height(thigh, calf), 3),
        "height_source": "measured" if config.height else "estimated",
        "mass_kg": config.mass or NOMINAL_MASS_KG,
        "mass_source": "measured" if config.mass else "nominal",
        "steps_averaged": len(steps),
        "step_duration_s": round(float(durations.mean()), 4),
        "step_duration_sd_s": round(float(durations.std(ddof=1)) if len(steps) > 1 else 0.0, 4),
        "stance_steps": {side: sum(s.stance == side for s in steps) for side in ("R", "L")},
        "events": event_statistics(steps),
        "event_definitions": "docs/prepare_data.md",
        "heel_strike_method": _heel_strike_text(config),
        "marker_set": _marker_set_text(settings),
        "filter": _filter_text(config.cutoff_hz),
        "steps": [_step_record(s, raw) for s in steps],
    }
    meta.update(_lab_metadata(config, trials, gaps))
    if agreement.size:
        meta["plate_agreement"] = {"pairs": int(agreement.size), "mean_frames": round(float(agreement.mean()), 2),
                                   "max_abs_frames": round(float(np.abs(agreement).max()), 2)}
    return meta


def _marker_set_text(settings: TrialSettings) -> str:
    if settings.angles:
        return "OpenSim IK coordinates as virtual sagittal markers (docs/prepare_data.md)"
    return settings.marker_map.description


def _lab_metadata(config: PrepareDataConfig, trials: list[TrialAnalysis], gaps: list[GapReport]) -> dict[str, Any]:
    """Keys written only when used: marker map, static trial, angles, treadmill, gap filling."""
    meta: dict[str, Any] = {}
    if config.markers != "fukuchi" and not config.angles:
        meta["marker_map"] = config.markers
    if config.static is not None:
        meta["static_trial"] = config.static.name
    if config.angles:
        meta["angles"] = f"{config.angles} inverse kinematics"
    if any(t.treadmill for t in trials):
        meta["treadmill_trials"] = [t.markers.path.name for t in trials if t.treadmill]
    repaired = {t.markers.path.name: g.summary() for t, g in zip(trials, gaps)
                if g.trimmed_start or g.trimmed_end or g.from_cluster or g.interpolated}
    if repaired:
        meta["gaps"] = repaired
    return meta


def _filter_text(cutoff: float) -> str:
    single = cutoff / DOUBLE_PASS_CORRECTION
    return (f"zero-phase Butterworth low-pass, order {ORDER} run forward and backward, -3 dB at {cutoff:g} Hz "
            f"(single-pass cut-off {single:.2f} Hz)")


def _heel_strike_text(config: PrepareDataConfig) -> str:
    if config.heel_strike == "forces":
        return f"forces: onset of vertical plate force above {config.force_threshold:g} N"
    return (f"markers: maxima of heel forward of pelvis centre (Zeni et al. 2008), refined to the peak upward "
            f"heel acceleration (Jiang et al.) within {REFINE_WINDOW_S:g} s")


def _step_record(step: Step, raw: list[Path]) -> dict[str, Any]:
    return {"trial": raw[step.trial].name, "stance": step.stance, "heel_strike_s": round(step.start, 4),
            "next_heel_strike_s": round(step.end, 4), "duration_s": round(step.duration, 4)}


def _write(config: PrepareDataConfig, artifact: Path, subject: Subject, trials: list[TrialAnalysis],
           averaged: AveragedStep) -> None:
    """Write the artifact and the subject file (both atomically; nothing on failure)."""
    inputs: dict[str, Path | str] = {"static": config.static} if config.static is not None else {}
    for i, t in enumerate(trials, start=1):
        inputs[f"trial{i}"] = t.markers.path
        if t.forces is not None:
            inputs[f"forces{i}"] = t.forces.path
    try:
        with write_artifact(artifact, kind="prepare-data", config=as_dict(config), inputs=inputs) as h5:
            _fill_artifact(h5, subject, trials, averaged)
            write_subject_csv(config.output, subject)
    except OSError as error:
        raise ConfigError(f"cannot write the output ({error})", key="--output") from error


def _fill_artifact(h5: Any, subject: Subject, trials: list[TrialAnalysis], averaged: AveragedStep) -> None:
    """Per-step angles, step table, heel strikes and walking directions."""
    h5.attrs["subject"] = subject.name
    group = h5.create_group("steps")
    group.create_dataset("t", data=averaged.t)
    group.create_dataset("s", data=averaged.t / averaged.t[-1])
    for name, values in averaged.stacked.items():
        group.create_dataset(name, data=values)
    steps = [s for t in trials for s in t.steps]
    table = {"trial": [s.trial for s in steps], "stance": np.array([s.stance for s in steps]),
             "heel_strike_s": [s.start for s in steps], "next_heel_strike_s": [s.end for s in steps],
             "duration_s": [s.duration for s in steps], "speed_m_s": [s.speed for s in steps]}
    table.update({f"{e}_s": [s.events[e] for s in steps] for e in steps[0].events})
    write_table(h5, "step_table", table)
    strikes = [(i, t, leg, kind) for i, tr in enumerate(trials)
               for kind, found in (("markers", tr.marker_strikes), ("forces", tr.plate_strikes))
               for t, leg in found]
    write_table(h5, "heel_strikes", {"trial": [s[0] for s in strikes], "time_s": [s[1] for s in strikes],
                                     "leg": np.array([s[2] for s in strikes]),
                                     "source": np.array([s[3] for s in strikes])})
    write_table(h5, "trials", {"file": np.array([t.markers.path.name for t in trials]),
                               "rate_hz": [t.markers.rate for t in trials],
                               "frames": [t.markers.frames for t in trials]})
    h5.create_dataset("walking_direction", data=np.array([t.direction for t in trials]))
