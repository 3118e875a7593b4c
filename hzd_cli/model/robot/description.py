"""The robot YAML beside a URDF: what the URDF cannot say (format in docs/robots.md).

Names may contain ``{stance}`` and ``{swing}``, replaced by the side names of
``sides`` (the canonical labelling: after every impact the state is relabelled so
that the stance leg is again the ``stance`` side). Every key is checked; an unknown
key or a value of the wrong type is a :class:`RobotModelError` naming the file and key.
"""

from __future__ import annotations

import math
import os

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hzd_cli.errors import RobotModelError
from hzd_cli.model.outputs.definitions import OUTPUTS

BASE_COORDINATES = ("x", "z", "pitch")
#: Contact types and the world components each holds: x, z (force), pitch (moment).
CONTACT_TYPES = {"point": ("x", "z"), "flat": ("x", "z", "pitch"), "vertical": ("z",)}


@dataclass(frozen=True)
class ContactSpec:
    """A contact role: a point of the robot held on the ground while active.

    Attributes:
        point: Point role (key of ``points``).
        type: ``point`` (x, z held: 2 constraints), ``flat`` (x, z and pitch: 3) or
            ``vertical`` (z only: a second point of a foot whose first point holds x).
        friction: Static friction coefficient mu of the friction cone (Zhao (15)).
    """

    point: str
    type: str
    friction: float


@dataclass(frozen=True)
class ActuatorSpec:
    """An actuator: a URDF joint, or a torque on a relative segment pitch.

    Attributes:
        joint: URDF joint name, or None.
        relative: (segment, segment or 'world'): torque on pitch(first) - pitch(second).
        limit: Torque bound [N m] (physical constraint, Zhao RC8).
    """

    joint: str | None
    relative: tuple[str, str] | None
    limit: float


@dataclass(frozen=True)
class SpringSpec:
    """A linear spring-damper between two coordinates (series elasticity, Zhao (19)-(21)).

    The spring torque tau_sp = K (q_a - q_b) + D (v_a - v_b) acts as -tau_sp on ``a`` and
    +tau_sp on ``b``.

    Attributes:
        name: Spring name.
        joints: (a, b) coordinate names, e.g. (motor, leg link).
        stiffness: K [N m/rad].
        damping: D [N m s/rad].
    """

    name: str
    joints: tuple[str, str]
    stiffness: float
    damping: float


@dataclass(frozen=True)
class ClosureSpec:
    """A linear holonomic constraint sum_j c_j q_j = const that closes a kinematic loop
    (e.g. a parallelogram leg); always active, in every domain.

    Attributes:
        name: Closure name.
        coefficients: Coordinate name -> coefficient c_j.
    """

    name: str
    coefficients: dict[str, float]


@dataclass(frozen=True)
class DomainSpec:
    """One vertex of the domain cycle (Zhao (2)) with the edge leaving it.

    Attributes:
        name: Domain name.
        contacts: Active contact roles (holonomic constraints).
        actuators: Actuator names used in this domain.
        guard: ('height', point role) or ('normal_force', contact role).
        impact: Contact roles established by the impact on the outgoing edge (empty: smooth).
        relabel: Whether the outgoing edge swaps stance and swing.
        holds: Contacts of this domain that the impact holds too and the next domain releases
            (they leave the ground with zero velocity; e.g. AMBER2's trailing toe at the toe
            strike, which a released plastic impact would push into the ground).
        outputs: Position outputs this domain controls (Zhao (30): the rows of H_v it takes),
            or None for all of the gait's.
    """

    name: str
    contacts: tuple[str, ...]
    actuators: tuple[str, ...]
    guard: tuple[str, str]
    impact: tuple[str, ...]
    relabel: bool
    outputs: tuple[str, ...] | None = None
    holds: tuple[str, ...] = ()


@dataclass
class RobotDescription:
    """The parsed robot YAML (templates resolved)."""

    path: Path
    name: str
    description: str
    urdf: dict[str, Any]
    base: tuple[str, ...]
    sides: dict[str, str]
    points: dict[str, str]
    segments: dict[str, tuple[str, str]]
    feet: dict[str, tuple[str, str]]
    lengths: dict[str, tuple[str, str]]
    contacts: dict[str, ContactSpec]
    actuators: dict[str, ActuatorSpec]
    relabel_swap: list[tuple[str, str]]
    relabel_negate: list[str]
    guard_seed: dict[str, float]
    hybrid: dict[str, list[DomainSpec]]
    lock: list[str] = field(default_factory=list)
    springs: list[SpringSpec] = field(default_factory=list)
    closures: list[ClosureSpec] = field(default_factory=list)
    outputs: dict[str, dict[str, float]] = field(default_factory=dict)
    reference: str = "human"
    start: Path | None = None
    subject: Path | None = None
    optimize: dict[str, str | float] = field(default_factory=dict)
    design: Path | None = None

    @property
    def directory(self) -> Path:
        return self.path.parent

    def foot_of(self, role: str) -> str:
        """The foot a contact role belongs to (the ``feet`` entry holding its point), or its point:
        the contacts of one foot share one friction cone (Zhao (15)), whichever of them holds x."""
        point = self.contacts[role].point
        return next((foot for foot, pair in self.feet.items() if point in pair), point)


TOP_KEYS = {"name", "description", "urdf", "base", "sides", "points", "segments", "feet", "lengths", "contacts",
            "actuators", "relabel", "guard_seed", "hybrid", "lock", "springs", "closures", "outputs", "reference",
            "start", "subject", "optimize", "design"}
#: Options of ``hzd optimize`` a robot YAML may set for the robot (``optimize:``); flags win.
OPTIMIZE_KEYS = ("method", "outputs", "intervals", "strike_speed")
#: Keys of ``optimize:`` that are numbers [m/s] (as ``--strike-speed``), each greater than zero.
OPTIMIZE_SPEEDS = ("strike_speed",)
#: What ``hzd optimize`` fits a robot's gait to: human data (Ames (20), Zhao (52)) or a SLIP
#: walking gait (Zhao (63)).
REFERENCES = ("human", "slip")


def parse_robot_description(raw: dict[str, Any], path: Path) -> RobotDescription:
    """Check a robot YAML mapping and resolve it (``path``: the file it came from, for errors and
    for the files it names; the caller checks that the start gait exists)."""
    p = path
    r = _Reader(p, raw)
    for key in raw:
        if key not in TOP_KEYS:
            raise RobotModelError(f"unknown key '{key}'; known keys: {', '.join(sorted(TOP_KEYS))}", file=p, name=key)
    sides = r.mapping("sides", str)
    if set(sides) != {"stance", "swing"} or sides["stance"] == sides["swing"]:
        raise RobotModelError("'sides' must map stance and swing to two different side names", file=p, name="sides")
    r.sides = sides
    base = tuple(r.get("base", list))
    for b in base:
        if b not in BASE_COORDINATES:
            raise RobotModelError(f"unknown base coordinate '{b}'; use some of {BASE_COORDINATES}", file=p, name="base")
    points = {k: r.sub(v) for k, v in r.mapping("points", str).items()}
    segments = {k: r.pair(f"segments.{k}", v) for k, v in r.mapping("segments", list).items()}
    feet = {k: r.pair(f"feet.{k}", v) for k, v in r.mapping("feet", list, optional=True).items()}
    lengths = {k: r.pair(f"lengths.{k}", v) for k, v in r.mapping("lengths", list).items()}
    for key, (a, b) in [*segments.items(), *feet.items(), *lengths.items()]:
        for role in (a, b):
            if role not in points:
                raise RobotModelError(f"'{key}' uses point '{role}', which 'points' does not define", file=p, name=key)
    contacts = {k: _contact(r, k, v) for k, v in r.mapping("contacts", dict).items()}
    for k, c in contacts.items():
        if c.point not in points:
            raise RobotModelError(f"contact '{k}' names point '{c.point}', which 'points' does not define", file=p,
                                  name=f"contacts.{k}")
    actuators = {k: _actuator(r, k, v, {**segments, **feet}) for k, v in r.mapping("actuators", dict).items()}
    relabel = r.get("relabel", dict)
    extra = set(relabel) - {"swap", "negate"}
    if extra:
        raise RobotModelError(f"unknown relabel key '{sorted(extra)[0]}' (use swap, negate)", file=p, name="relabel")
    swap = [r.pair("relabel.swap", s) for s in relabel.get("swap", [])]
    negate = [r.sub(n) for n in relabel.get("negate", [])]
    seed = {r.sub(k): float(v) for k, v in r.mapping("guard_seed", (int, float), optional=True).items()}
    joint_outputs = {k: _joint_output(r, k, v) for k, v in r.mapping("outputs", dict, optional=True).items()}
    hybrid = {name: [_domain(r, name, i, d, contacts, actuators, points) for i, d in enumerate(cycle)]
              for name, cycle in r.mapping("hybrid", list).items()}
    lock = [r.sub(j) for j in raw.get("lock", [])]
    springs = [_spring(r, i, s) for i, s in enumerate(raw.get("springs", []))]
    closures = [_closure(r, i, c) for i, c in enumerate(raw.get("closures", []))]
    reference = str(raw.get("reference", "human"))
    if reference not in REFERENCES:
        raise RobotModelError(f"unknown reference '{reference}'; use one of {', '.join(REFERENCES)}", file=p,
                              name="reference")
    start = None if raw.get("start") is None else p.parent / str(raw["start"])
    design = None if raw.get("design") is None else p.parent / str(raw["design"])
    subject = None if raw.get("subject") is None else Path(os.path.normpath(p.parent / str(raw["subject"])))
    optimize = _optimize(r)
    return RobotDescription(p, r.get("name", str), str(raw.get("description", "")), r.get("urdf", dict), base, sides,
                            points, segments, feet, lengths, contacts, actuators, swap, negate, seed, hybrid, lock,
                            springs, closures, joint_outputs, reference, start, subject, optimize, design)


def _optimize(r: _Reader) -> dict[str, str | float]:
    """``optimize:``: names and counts as the flags' text; a speed a finite number > 0."""
    out: dict[str, str | float] = {}
    for key, value in r.mapping("optimize", (str, int, float), optional=True).items():
        name = f"optimize.{key}"
        if key not in OPTIMIZE_KEYS:
            raise RobotModelError(f"unknown key '{name}'; use some of {', '.join(OPTIMIZE_KEYS)}", file=r.path,
                                  name=name)
        if key in OPTIMIZE_SPEEDS:
            if isinstance(value, (bool, str)) or not (math.isfinite(value) and value > 0.0):
                raise RobotModelError(f"'{name}' must be a speed > 0 [m/s], got {value!r}", file=r.path, name=name)
            out[key] = float(value)
        elif isinstance(value, float):
            raise RobotModelError(f"'{name}' has the wrong type", file=r.path, name=name)
        else:
            out[key] = str(value)
    return out


def _joint_output(r: _Reader, key: str, raw: dict[str, Any]) -> dict[str, float]:
    """A linear output y = sum_j c_j q_j of joint coordinates (Zhao (25), e.g. ATRIAS Ex. 10)."""
    if key in OUTPUTS:
        raise RobotModelError(f"output '{key}' is a built-in output; give the robot's own output another name",
                              file=r.path, name=f"outputs.{key}")
    if not raw or not all(isinstance(v, (int, float)) for v in raw.values()):
        raise RobotModelError("an output maps joint names to coefficients, {JOINT: c, ...}", file=r.path,
                              name=f"outputs.{key}")
    return {r.sub(j): float(c) for j, c in raw.items()}


def _spring(r: _Reader, index: int, raw: Any) -> SpringSpec:
    key = f"springs[{index}]"
    if not isinstance(raw, dict) or set(raw) - {"name", "joints", "stiffness", "damping"} or "stiffness" not in raw:
        raise RobotModelError("a spring has keys name, joints: [A, B], stiffness, damping", file=r.path, name=key)
    a, b = r.pair(f"{key}.joints", raw.get("joints"))
    return SpringSpec(r.sub(raw.get("name", f"spring{index}")), (a, b), float(raw["stiffness"]),
                      float(raw.get("damping", 0.0)))


def _closure(r: _Reader, index: int, raw: Any) -> ClosureSpec:
    key = f"closures[{index}]"
    if not isinstance(raw, dict) or set(raw) - {"name", "coefficients"} or not isinstance(raw.get("coefficients"), dict):
        raise RobotModelError("a closure has keys name, coefficients: {JOINT: c, ...}", file=r.path, name=key)
    return ClosureSpec(r.sub(raw.get("name", f"closure{index}")),
                       {r.sub(k): float(v) for k, v in raw["coefficients"].items()})


class _Reader:
    """Typed access to the raw YAML with errors that name the key."""

    def __init__(self, path: Path, raw: dict[str, Any]) -> None:
        self.path, self.raw, self.sides = path, raw, {"stance": "{stance}", "swing": "{swing}"}

    def get(self, key: str, kind: type) -> Any:
        if key not in self.raw:
            raise RobotModelError(f"required key '{key}' is missing", file=self.path, name=key)
        value = self.raw[key]
        if not isinstance(value, kind):
            raise RobotModelError(f"'{key}' must be a {kind.__name__}", file=self.path, name=key)
        return value

    def mapping(self, key: str, kind: Any, optional: bool = False) -> dict[str, Any]:
        if optional and key not in self.raw:
            return {}
        value = self.get(key, dict)
        for k, v in value.items():
            if not isinstance(v, kind):
                raise RobotModelError(f"'{key}.{k}' has the wrong type", file=self.path, name=f"{key}.{k}")
        return value

    def sub(self, text: str) -> str:
        return str(text).replace("{stance}", self.sides["stance"]).replace("{swing}", self.sides["swing"])

    def pair(self, key: str, value: Any) -> tuple[str, str]:
        if not (isinstance(value, (list, tuple)) and len(value) == 2):
            raise RobotModelError(f"'{key}' must be a list of two names", file=self.path, name=key)
        return self.sub(value[0]), self.sub(value[1])


def _contact(r: _Reader, key: str, raw: dict[str, Any]) -> ContactSpec:
    unknown = set(raw) - {"point", "type", "friction"}
    if unknown or "point" not in raw:
        raise RobotModelError("a contact needs 'point' and may have 'type', 'friction'", file=r.path,
                              name=f"contacts.{key}")
    kind = raw.get("type", "point")
    if kind not in CONTACT_TYPES:
        raise RobotModelError(f"contact type '{kind}' is not one of {tuple(CONTACT_TYPES)}", file=r.path,
                              name=f"contacts.{key}")
    return ContactSpec(str(raw["point"]), kind, float(raw.get("friction", 0.8)))


def _actuator(r: _Reader, key: str, raw: dict[str, Any], segments: dict[str, tuple[str, str]]) -> ActuatorSpec:
    unknown = set(raw) - {"joint", "relative", "limit"}
    if unknown or ("joint" in raw) == ("relative" in raw):
        raise RobotModelError("an actuator needs exactly one of 'joint', 'relative' (and may have 'limit')",
                              file=r.path, name=f"actuators.{key}")
    limit = float(raw.get("limit", float("inf")))
    if "joint" in raw:
        return ActuatorSpec(r.sub(raw["joint"]), None, limit)
    a, b = r.pair(f"actuators.{key}.relative", raw["relative"])
    for seg in (a, b):
        if seg != "world" and seg not in segments:
            raise RobotModelError(f"actuator '{key}' names segment '{seg}', which 'segments' does not define",
                                  file=r.path, name=f"actuators.{key}")
    return ActuatorSpec(None, (a, b), limit)


def _domain(r: _Reader, variant: str, index: int, raw: Any, contacts: dict[str, ContactSpec],
            actuators: dict[str, ActuatorSpec], points: dict[str, str]) -> DomainSpec:
    key = f"hybrid.{variant}[{index}]"
    if not isinstance(raw, dict) or set(raw) - {"name", "contacts", "actuators", "guard", "reset", "outputs"}:
        raise RobotModelError("a domain has keys name, contacts, actuators, guard, reset (and may have outputs)",
                              file=r.path, name=key)
    outputs = raw.get("outputs")
    if outputs is not None and not (isinstance(outputs, list) and all(isinstance(o, str) for o in outputs)):
        raise RobotModelError("a domain's outputs are a list of output names", file=r.path, name=f"{key}.outputs")
    for k in ("name", "contacts", "actuators", "guard", "reset"):
        if k not in raw:
            raise RobotModelError(f"domain lacks '{k}'", file=r.path, name=key)
    for c in raw["contacts"]:
        if c not in contacts:
            raise RobotModelError(f"domain contact '{c}' is not defined under 'contacts'", file=r.path, name=key)
    for a in raw["actuators"]:
        if a not in actuators:
            raise RobotModelError(f"domain actuator '{a}' is not defined under 'actuators'", file=r.path, name=key)
    guard = raw["guard"]
    if not (isinstance(guard, dict) and len(guard) == 1 and next(iter(guard)) in ("height", "normal_force")):
        raise RobotModelError("guard must be {height: POINT} or {normal_force: CONTACT}", file=r.path, name=key)
    kind, target = next(iter(guard.items()))
    if (kind == "height" and target not in points) or (kind == "normal_force" and target not in contacts):
        raise RobotModelError(f"guard names unknown {('point' if kind == 'height' else 'contact')} '{target}'",
                              file=r.path, name=key)
    reset = raw["reset"]
    if not isinstance(reset, dict) or set(reset) - {"impact", "relabel", "holds"}:
        raise RobotModelError("reset must be {impact: [CONTACT...], holds: [CONTACT...], relabel: BOOL}",
                              file=r.path, name=key)
    impact = tuple(reset.get("impact", []))
    for c in impact:
        if c not in contacts:
            raise RobotModelError(f"impact contact '{c}' is not defined under 'contacts'", file=r.path, name=key)
    holds = tuple(reset.get("holds", []))
    for c in holds:
        if c not in raw["contacts"] or not impact:
            raise RobotModelError(f"reset holds '{c}': it must be a contact of this domain, on an edge with an impact",
                                  file=r.path, name=key)
    return DomainSpec(str(raw["name"]), tuple(raw["contacts"]), tuple(raw["actuators"]), (kind, str(target)),
                      impact, bool(reset.get("relabel", False)), None if outputs is None else tuple(outputs), holds)
