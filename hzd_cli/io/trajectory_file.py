"""Exported joint trajectories in three formats a joint controller can read without hzd.

* HDF5 (the ``trajectory`` artifact): datasets ``t``, ``tau`` (N,), ``q``, ``v`` (N, nq),
  ``u`` (N, m), ``coordinates``, ``actuators``; attributes ``step_time``, ``rate``,
  ``method``, ``relabel_yaml``.
* CSV: a header row ``t [s], tau [s], <coordinate> [rad|m], <coordinate>_vel [rad/s|m/s],
  <actuator>_torque [N m]`` and one row per sample.
* YAML: ``step_time``, ``rate``, ``method``, ``relabel``, ``coordinates``, ``actuators``,
  ``samples: {t, tau, positions: {name: [...]}, velocities: {...}, torques: {...}}``.

Trajectories are for a step with the ``stance`` side of the robot YAML on the ground; on the
next step swap the coordinates listed in ``relabel`` (the relabelling of Ames (8)).

A multi-domain gait adds each sample's domain: HDF5 ``domain`` (N,) and ``domain_names``, a
last CSV column ``domain [index: <name 0>, <name 1>, ...]`` (the header names the cycle's
domains in order, so a CSV file is as complete as the other formats), YAML ``samples.domain``
and ``domains`` (names). At a domain switch the states before and after the reset are both
samples, at the same t.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
import yaml

from hzd_cli.errors import InputDataError
from hzd_cli.io.artifact import read_artifact, read_strings, write_text_atomic
from hzd_cli.io.strict_yaml import parse_yaml, read_text, shown
from hzd_cli.model.control.joint_trajectory import JointTrajectory


def unit_of(coordinate: str) -> tuple[str, str]:
    """(position unit, velocity unit) of a coordinate: base translations are in m."""
    return ("m", "m/s") if coordinate in ("base_x", "base_z") else ("rad", "rad/s")


def csv_header(traj: JointTrajectory) -> list[str]:
    names = ["t [s]", "tau [s]"] + [f"{c} [{unit_of(c)[0]}]" for c in traj.coordinates]
    names += [f"{c}_vel [{unit_of(c)[1]}]" for c in traj.coordinates]
    names += [f"{a}_torque [N m]" for a in traj.actuators]
    return names + ([f"domain [index: {', '.join(traj.domain_names)}]"] if traj.domain is not None else [])


def write_csv(path: Path, traj: JointTrajectory) -> None:
    columns = [traj.t, traj.tau, traj.q, traj.v, traj.u] + ([traj.domain] if traj.domain is not None else [])
    rows = np.column_stack(columns)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(csv_header(traj))
    writer.writerows([[f"{v:.12g}" for v in row] for row in rows])
    write_text_atomic(path, buf.getvalue())


def as_mapping(traj: JointTrajectory, rate: float, relabel: list[list[str]]) -> dict:
    return {"step_time": traj.step_time, "rate": rate, "method": traj.method, "relabel": relabel,
            "coordinates": traj.coordinates, "actuators": traj.actuators,
            "samples": {"t": traj.t.tolist(), "tau": traj.tau.tolist(),
                        "positions": {c: traj.q[:, k].tolist() for k, c in enumerate(traj.coordinates)},
                        "velocities": {c: traj.v[:, k].tolist() for k, c in enumerate(traj.coordinates)},
                        "torques": {a: traj.u[:, k].tolist() for k, a in enumerate(traj.actuators)},
                        **({"domain": traj.domain.tolist()} if traj.domain is not None else {})},
            **({"domains": traj.domain_names} if traj.domain is not None else {})}


def write_yaml(path: Path, traj: JointTrajectory, rate: float, relabel: list[list[str]]) -> None:
    write_text_atomic(path, yaml.safe_dump(as_mapping(traj, rate, relabel), sort_keys=False))


def read_trajectory(path: Path | str) -> JointTrajectory:
    """Read a trajectory from its HDF5 artifact, CSV or YAML file.

    Raises:
        InputDataError: a CSV or YAML file that is not one hzd export-trajectory writes (a key or
            column missing, a cell that is not a number) or holds NaN or infinity.
    """
    p = Path(path)
    if p.suffix in (".h5", ".hdf5"):
        with read_artifact(p, "trajectory") as h5:
            domain = h5["domain"][()] if "domain" in h5 else None
            return JointTrajectory(h5["t"][()], h5["tau"][()], h5["q"][()], h5["v"][()], h5["u"][()],
                                   read_strings(h5["coordinates"]), read_strings(h5["actuators"]),
                                   float(h5.attrs["step_time"]), str(h5.attrs["method"]), domain,
                                   read_strings(h5["domain_names"]) if domain is not None else [])
    readers = {".yaml": _read_yaml, ".yml": _read_yaml, ".csv": _read_csv}
    if p.suffix not in readers:
        raise InputDataError("unknown trajectory format (use .h5, .csv or .yaml)", file=p)
    try:
        traj = readers[p.suffix](p)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as error:
        raise InputDataError(f"not a trajectory of hzd export-trajectory ({shown(error)})", file=p) from None
    if not all(np.isfinite(a).all() for a in (traj.t, traj.tau, traj.q, traj.v, traj.u)):
        raise InputDataError("holds a value that is not a finite number", file=p)
    return traj


def _read_yaml(p: Path) -> JointTrajectory:
    data = parse_yaml(read_text(p, "trajectory YAML"), p)
    s = data["samples"]
    coords, acts = list(data["coordinates"]), list(data["actuators"])
    return JointTrajectory(np.array(s["t"]), np.array(s["tau"]),
                           np.array([s["positions"][c] for c in coords]).T,
                           np.array([s["velocities"][c] for c in coords]).T,
                           np.array([s["torques"][a] for a in acts]).T.reshape(len(s["t"]), len(acts)),
                           coords, acts, float(data["step_time"]), str(data["method"]),
                           np.array(s["domain"], dtype=int) if "domain" in s else None,
                           list(data.get("domains", [])))


def _read_csv(p: Path) -> JointTrajectory:
    rows = list(csv.reader(io.StringIO(read_text(p, "trajectory CSV"), newline="")))
    header = [h.split(" [")[0] for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    coords = [h for h in header[2:] if not h.endswith(("_vel", "_torque")) and h != "domain"]
    acts = [h[:-len("_torque")] for h in header if h.endswith("_torque")]
    n = len(coords)
    domain, names = None, []
    if "domain" in header:
        column = header.index("domain")
        domain = data[:, column].astype(int)
        unit = rows[0][column].partition(" [")[2].rstrip("]")
        names = [s.strip() for s in unit.split(":", 1)[1].split(",")] if unit.startswith("index:") else []
    return JointTrajectory(data[:, 0], data[:, 1], data[:, 2:2 + n], data[:, 2 + n:2 + 2 * n],
                           data[:, 2 + 2 * n:2 + 2 * n + len(acts)], coords, acts, float(data[-1, 0]),
                           "read from CSV", domain, names)
