"""Stage ``slip``: a stable walking gait of the spring-mass (SLIP) model, Zhao Sect. II-B, Fig. 5.

For the given mass, leg stiffness and rest length it finds the symmetric periodic walks of
the bipedal spring-mass model (Geyer et al. 2006) at one touch-down angle, or at each angle
of a grid with ``search`` (keeping the most stable), at a given energy or mean speed; checks
stability by the eigenvalues of the 2 x 2 Jacobian of the VLO return map and a perturbed
multi-step walk (:mod:`hzd_cli.model.slip.gait`, :mod:`hzd_cli.model.slip.perturbation`); and
samples the centre-of-mass trajectory of one step, touch-down to touch-down: the reference of
the SLIP-inspired optimization's cost (Zhao (59)).

Defaults approximate ATRIAS (robots/atrias/README.md): mass 58.19 kg (the robot's total;
the legs, 2.3 kg each, are light, as the model assumes); rest length 0.9 m, the straight
four-bar leg (1 m) bent to the working length of the robot's gaits (its guard seed has
0.92 m legs); stiffness 43.35 kN/m, the radial stiffness of that leg with the motors held.
Derivation: the foot is at hip + 0.5 u(theta_thigh) + 0.5 u(theta_shin) [m], so the leg
length is L = cos(q / 2) with q = theta_thigh - theta_shin; a radial force loads the two
series springs (K = 4118.3 N m/rad each, in series between motor and link) with equal and
opposite torques, so with the motors held the spring energy is V = K dq^2 / 4 and
k = V''(q) / L'(q)^2 = 2 K / sin^2(q / 2) = 2 K / (1 - L^2) = 43.35 kN/m at L = 0.9 m
(unloaded; the leg stiffens slightly under load, which the linear SLIP ignores).

Artifact (kind ``slip``): root attributes ``stable``, ``spectral_radius``, ``mass`` [kg],
``stiffness`` [N/m], ``rest_length`` [m], ``gravity`` [m/s^2], ``touchdown_angle`` [rad],
``energy`` [J], ``speed``, ``apex_speed`` [m/s], ``step_length`` [m], ``step_time``,
``double_support_time``, ``liftoff_time`` [s], ``fixed_point_residual``, ``geyer_slope``,
``fd_step``, ``check_growth``, ``check_linear_error``, ``rate`` [Hz]; datasets
``fixed_point`` (2,) (z [m], z' [m/s] at VLO), ``jacobian`` (2, 2), ``eigenvalues_real``,
``eigenvalues_imag`` (2,), ``check_deviations``, ``check_predicted`` (steps + 1,); group
``trajectory`` with columns t [s], x, z [m], xdot, zdot [m/s], phase (``double_support`` /
``single_support``), t = 0 at touch-down, x from the stance foot; group ``search`` (with
``search``) with columns touchdown_angle_deg, gaits, apex_height, energy, speed,
spectral_radius (NaN where no gait).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.io.artifact import write_artifact, write_table
from hzd_cli.io.config import as_dict
from hzd_cli.model.simulation.simulator import Tolerances
from hzd_cli.model.slip.com_trajectory import ComTrajectory, com_trajectory
from hzd_cli.model.slip.domains import TOLERANCES
from hzd_cli.model.slip.gait import SlipGait, gaits_at_energy, gaits_at_speed
from hzd_cli.model.slip.model import SlipModel
from hzd_cli.model.slip.perturbation import PerturbationCheck, perturbation_check
from hzd_cli.stages.slip_gait_config import DEFAULT_SPEED, DEFAULT_TOUCHDOWN_ANGLE, SlipConfig


@dataclass
class AngleRow:
    """One touch-down angle of a search: its most stable gait, or None."""

    angle: float
    gait: SlipGait | None
    count: int


@dataclass
class SlipResult:
    """The chosen gait, its check, its CoM trajectory and the search table."""

    config: SlipConfig
    gait: SlipGait
    check: PerturbationCheck
    trajectory: ComTrajectory
    rows: list[AngleRow] = field(default_factory=list)
    seconds: float = 0.0
    artifact: Path | None = None

    def summary(self) -> dict[str, Any]:
        g, c = self.gait, self.check
        return {"stage": "slip", "mass": g.model.mass, "stiffness": g.model.stiffness,
                "rest_length": g.model.rest_length, "touchdown_angle": math.degrees(g.model.touchdown_angle),
                "energy": g.energy, "speed": g.speed, "stable": g.stable, "spectral_radius": g.spectral_radius,
                "eigenvalues_real": g.eigenvalues.real.tolist(), "eigenvalues_imag": g.eigenvalues.imag.tolist(),
                "fixed_point": g.fixed_point.tolist(), "apex_height": float(g.fixed_point[0]),
                "apex_speed": g.apex_speed, "fixed_point_residual": g.residual, "geyer_slope": g.geyer_slope,
                "step_length": g.step_length, "step_time": g.step_time,
                "double_support_time": g.double_support_time, "check_growth": c.growth,
                "check_linear_error": c.linear_error, "samples": int(self.trajectory.t.size),
                "searched_angles": len(self.rows), "seconds": self.seconds,
                "artifact": str(self.artifact) if self.artifact else None}

    def report(self) -> str:
        g, c = self.gait, self.check
        verdict = "STABLE" if g.stable else "UNSTABLE"
        lines = [f"{verdict} SLIP walk: alpha_TD = {math.degrees(g.model.touchdown_angle):.2f} deg, "
                 f"E = {g.energy:.3f} J, m = {g.model.mass:g} kg, k = {g.model.stiffness:g} N/m, "
                 f"r0 = {g.model.rest_length:g} m ({self.seconds:.2f} s)",
                 f"fixed point at VLO: z = {g.fixed_point[0]:.6f} m, z' = {g.fixed_point[1]:.1e} m/s, "
                 f"x' = {g.apex_speed:.4f} m/s, |P(u) - u| = {g.residual:.1e}",
                 f"eigenvalues: {', '.join(f'{e:.4f}' for e in g.eigenvalues)}; max |lambda| = "
                 f"{g.spectral_radius:.4f} (Geyer's 1-D apex-map slope {g.geyer_slope:.4f})",
                 f"check: a walk perturbed along the dominant eigenvector changes by {c.growth:.4f} per step "
                 f"over {c.deviations.size - 1} steps; it follows J^n to {c.linear_error:.1e}",
                 f"step: length {g.step_length:.4f} m, time {g.step_time:.4f} s, speed {g.speed:.4f} m/s, "
                 f"double support {g.double_support_time:.4f} s; trajectory {self.trajectory.t.size} samples"]
        if self.rows:
            lines.append("search: alpha_TD [deg], gaits, z_VLO [m], E [J], speed [m/s], max |lambda|")
            for row in self.rows:
                r = row.gait
                lines.append(f"  {row.angle:6.2f}  none" if r is None else
                             f"  {row.angle:6.2f}  {row.count}  {r.fixed_point[0]:.4f}  {r.energy:.2f}  "
                             f"{r.speed:.4f}  {r.spectral_radius:.4f}")
        return "\n".join(lines + ([f"artifact: {self.artifact}"] if self.artifact else []))

    def write(self, path: Path) -> None:
        """Write the ``slip`` artifact (layout in the module docstring)."""
        g, c, tr = self.gait, self.check, self.trajectory
        with write_artifact(path, "slip", config=as_dict(self.config)) as h5:
            h5.attrs.update({"stable": g.stable, "spectral_radius": g.spectral_radius, "mass": g.model.mass,
                             "stiffness": g.model.stiffness, "rest_length": g.model.rest_length,
                             "gravity": g.model.gravity, "touchdown_angle": g.model.touchdown_angle,
                             "energy": g.energy, "speed": g.speed, "apex_speed": g.apex_speed,
                             "step_length": g.step_length, "step_time": g.step_time,
                             "double_support_time": g.double_support_time, "liftoff_time": tr.liftoff_time,
                             "fixed_point_residual": g.residual, "geyer_slope": g.geyer_slope,
                             "fd_step": g.fd_step, "check_growth": c.growth, "check_linear_error": c.linear_error,
                             "rate": self.config.rate})
            for key, value in (("fixed_point", g.fixed_point), ("jacobian", g.jacobian),
                               ("eigenvalues_real", g.eigenvalues.real), ("eigenvalues_imag", g.eigenvalues.imag),
                               ("check_deviations", c.deviations), ("check_predicted", c.predicted)):
                h5.create_dataset(key, data=value)
            write_table(h5, "trajectory", {"t": tr.t, "x": tr.x, "z": tr.z, "xdot": tr.xdot, "zdot": tr.zdot,
                                           "phase": tr.phase})
            if self.rows:
                write_table(h5, "search", search_columns(self.rows))


def search_columns(rows: list[AngleRow]) -> dict[str, np.ndarray]:
    """The search table as columns (NaN where an angle has no gait)."""
    def col(fn) -> np.ndarray:
        return np.array([math.nan if r.gait is None else fn(r.gait) for r in rows])

    return {"touchdown_angle_deg": np.array([r.angle for r in rows]), "gaits": np.array([r.count for r in rows]),
            "apex_height": col(lambda g: g.fixed_point[0]), "energy": col(lambda g: g.energy),
            "speed": col(lambda g: g.speed), "spectral_radius": col(lambda g: g.spectral_radius)}


def _positive(value: float, key: str, unit: str) -> None:
    if not (math.isfinite(value) and value > 0):
        raise ConfigError(f"must be a positive number [{unit}], got {value:g}", key=key)


def _angle(value: float, key: str) -> None:
    if not 0.0 < value < 90.0:
        raise ConfigError(f"{value:g} deg is outside (0, 90) deg (the leg's angle to the ground ahead)", key=key)


def validate(config: SlipConfig) -> None:
    """Check the options; raise a :class:`ConfigError` naming the first bad one."""
    for key, unit in (("mass", "kg"), ("stiffness", "N/m"), ("rest_length", "m"), ("rate", "Hz"),
                      ("fd_step", "m, m/s")):
        _positive(getattr(config, key), key.replace("_", "-"), unit)
    if config.touchdown_angle is not None:
        if config.search:
            raise ConfigError("give either --touchdown-angle or --search, not both", key="touchdown-angle")
        _angle(config.touchdown_angle, "touchdown-angle")
    if config.search:
        _angle(config.angle_min, "angle-min")
        _angle(config.angle_max, "angle-max")
        _positive(config.angle_step, "angle-step", "deg")
        if config.angle_max < config.angle_min:
            raise ConfigError(f"{config.angle_max:g} deg is below --angle-min {config.angle_min:g} deg",
                              key="angle-max")
    if config.energy is not None and config.speed is not None:
        raise ConfigError("give either --energy or --speed, not both", key="energy")
    for key in ("energy", "speed"):
        if getattr(config, key) is not None:
            _positive(getattr(config, key), key, "J" if key == "energy" else "m/s")
    if config.verify_steps < 1:
        raise ConfigError(f"must be at least 1, got {config.verify_steps}", key="verify-steps")


def gaits_for_angle(config: SlipConfig, angle_deg: float, tol: Tolerances) -> list[SlipGait]:
    """All gaits found at one touch-down angle, most stable first."""
    model = SlipModel(config.mass, config.stiffness, config.rest_length, math.radians(angle_deg))
    if config.energy is not None:
        return gaits_at_energy(model, config.energy, tol, fd_step=config.fd_step)
    return gaits_at_speed(model, config.speed if config.speed is not None else DEFAULT_SPEED, tol,
                          fd_step=config.fd_step)


def choose_gait(config: SlipConfig, tol: Tolerances) -> tuple[SlipGait, list[AngleRow]]:
    """The gait at the given angle, or the most stable over the search grid."""
    if config.search:
        count = int(math.floor((config.angle_max - config.angle_min) / config.angle_step + 1e-9)) + 1
        angles = [config.angle_min + i * config.angle_step for i in range(count)]
    else:
        angles = [config.touchdown_angle if config.touchdown_angle is not None else DEFAULT_TOUCHDOWN_ANGLE]
    rows = []
    for a in angles:
        gaits = gaits_for_angle(config, a, tol)
        rows.append(AngleRow(a, gaits[0] if gaits else None, len(gaits)))
    found = [r.gait for r in rows if r.gait is not None]
    if not found:
        where = (f"touch-down angles {angles[0]:g}..{angles[-1]:g} deg" if config.search
                 else f"touch-down angle {angles[0]:g} deg")
        target = f"E = {config.energy:g} J" if config.energy is not None else \
            f"speed {config.speed if config.speed is not None else DEFAULT_SPEED:g} m/s"
        raise InfeasibleError(f"no periodic walking gait of the SLIP at {where} and {target}",
                              hint="try --search, another --speed or --energy, or another --stiffness")
    best = min(found, key=lambda g: g.spectral_radius)
    if not best.stable and not config.allow_unstable:
        raise InfeasibleError(f"the periodic gait at touch-down angle {math.degrees(best.model.touchdown_angle):g} "
                              f"deg is unstable: max |lambda| = {best.spectral_radius:.4f} >= 1",
                              hint="try --search or another speed or energy; --allow-unstable writes it anyway")
    return best, rows if config.search else []


def slip_result(config: SlipConfig) -> SlipResult:
    """The ``slip`` stage's gait, checked, with its centre-of-mass path; nothing written."""
    validate(config)
    t0 = time.perf_counter()
    tol = TOLERANCES
    gait, rows = choose_gait(config, tol)
    check = perturbation_check(gait, tol, steps=config.verify_steps)
    return SlipResult(config, gait, check, com_trajectory(gait, tol, config.rate), rows, time.perf_counter() - t0)


def run_slip(config: SlipConfig) -> SlipResult:
    """The ``slip`` stage."""
    result = slip_result(config)
    path = config.output or Path("out") / "slip.h5"
    result.write(path)
    result.artifact = path
    return result
