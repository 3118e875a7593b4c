"""The MuJoCo copy of a robot, built from its URDF text and robot YAML (not from Pinocchio).

MuJoCo parses the URDF itself (masses, inertias, joint frames and axes), so an error in
hzd's reading of it shows up as a difference. Then the model is edited (MjSpec):

* the planar base: slide x, slide z, hinge about -y on the URDF's root link, in the
  order of the YAML's ``base`` (named ``base_x``, ``base_z``, ``base_pitch`` as in hzd);
* ``lock``-ed joints removed (their bodies welded at zero), every joint unlimited (hzd's
  model has no joint limits);
* a ground plane and, at each contact point of the YAML, a sphere with the contact's
  friction (:class:`EngineSettings`); only these spheres collide, with the ground;
* springs as fixed tendons (q_a - q_b) with the YAML's stiffness and damping;
* loop closures as fixed tendons held by equality constraints as rigid as MuJoCo allows
  (their constants set from the start state, :meth:`MujocoRobot.hold_closures`);
* each actuator as a general actuator on its joint, or on a fixed tendon with the
  actuator's column of B for a relative one, with the PD law of Zhao (54) as affine bias
  (force = ctrl - k_p L - k_d dL/dt, clamped to the torque limit).
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hzd_cli.errors import EngineError, RobotModelError
from hzd_cli.model.robot.robot import BASE_NAMES, Robot
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.engine_settings import EngineSettings
from hzd_cli.model.validation.stick_figure import add_stick_figure

LOG = logging.getLogger(__name__)
#: Base coordinate -> (MuJoCo joint type name, axis).
BASE_JOINTS = {"x": ("mjJNT_SLIDE", (1.0, 0.0, 0.0)), "z": ("mjJNT_SLIDE", (0.0, 0.0, 1.0)),
               "pitch": ("mjJNT_HINGE", (0.0, -1.0, 0.0))}


@dataclass
class MujocoRobot:
    """A compiled MuJoCo model of a robot and how its arrays map to hzd's.

    Attributes:
        robot: The hzd robot it copies.
        model: The ``mujoco.MjModel``.
        qpos: Index into ``qpos`` of each hzd coordinate, shape (nq,).
        qvel: Index into ``qvel`` of each hzd velocity, shape (nv,).
        actuators: YAML actuator names in MuJoCo's actuator order, shape (m,).
        columns: Their columns of B as rows, shape (m, nv): actuator length L = columns q.
        contact_geoms: Point role -> geom id of its contact sphere.
        closure_rows: Equality id of each loop closure of the YAML, in order.
    """

    robot: Robot
    model: Any
    qpos: np.ndarray
    qvel: np.ndarray
    actuators: tuple[str, ...]
    columns: np.ndarray
    contact_geoms: dict[str, int]
    closure_rows: list[int] = field(default_factory=list)

    def new_data(self) -> Any:
        """A fresh ``mujoco.MjData`` of the model."""
        return mujoco_module().MjData(self.model)

    def state(self, data: Any) -> tuple[np.ndarray, np.ndarray]:
        """(q (nq,), v (nv,)) of ``data`` in hzd's coordinates [m, rad, m/s, rad/s]."""
        return data.qpos[self.qpos].copy(), data.qvel[self.qvel].copy()

    def set_state(self, data: Any, q: np.ndarray, v: np.ndarray) -> None:
        """Put an hzd state (q (nq,), v (nv,)) into ``data`` and update its kinematics."""
        data.qpos[self.qpos] = q
        data.qvel[self.qvel] = v
        mujoco_module().mj_forward(self.model, data)

    def hold_closures(self, q: np.ndarray) -> None:
        """Set each closure's constant to its value sum_j c_j q_j at configuration q (nq,)."""
        values = self.robot.closure_matrix @ q
        for eq, value in zip(self.closure_rows, values):
            self.model.eq_data[eq, 0] = value


def build_mujoco_robot(robot: Robot, actuators: tuple[str, ...], kp: float, kd: float,
                       settings: EngineSettings = EngineSettings(),
                       link_scale: dict[str, float] | None = None) -> MujocoRobot:
    """Build and compile the MuJoCo copy of ``robot`` with PD actuators.

    Args:
        robot: The hzd robot (its URDF text and YAML description are used).
        actuators: YAML actuator names to create (a domain's actuators).
        kp: PD proportional gain k_p [N m/rad] of Zhao (54).
        kd: PD derivative gain k_d [N m s/rad].
        settings: Engine settings.
        link_scale: URDF link -> factor on its mass and rotational inertia in this copy only
            (a deliberately wrong model, to see what the check catches).

    Raises:
        RobotModelError: an actuator needs a reaction on the world, a point names an
            unknown frame, or a scaled link does not exist.
        EngineError: MuJoCo cannot read or compile the model.
    """
    mj = mujoco_module()
    refuse_world_torques(robot, actuators)
    spec = _parse_urdf(robot, settings)
    spec.option.timestep = settings.timestep
    spec.option.integrator = getattr(mj.mjtIntegrator, f"mjINT_{settings.integrator.upper()}")
    spec.option.cone = getattr(mj.mjtCone, f"mjCONE_{settings.cone.upper()}")
    spec.option.impratio = settings.impratio
    _add_base(spec, robot)
    _lock_and_unlimit(spec, robot)
    _scale_links(spec, robot, link_scale or {})
    spec.worldbody.add_geom(name="ground", type=mj.mjtGeom.mjGEOM_PLANE, size=[0.0, 0.0, 1.0],
                            contype=1, conaffinity=0, rgba=[0.8, 0.8, 0.8, 1.0])
    bodies = _point_bodies(robot)
    geoms = _add_contact_spheres(spec, robot, bodies, settings)
    add_stick_figure(spec, mj)
    _add_springs(spec, robot)
    closure_names = _add_closures(spec, robot, settings)
    columns = _add_actuators(spec, robot, actuators, kp, kd)
    model = _compile(spec, robot)
    qpos, qvel = _index_maps(model, robot)
    contact = {role: model.geom(name).id for role, name in geoms.items()}
    rows = [model.equality(name).id for name in closure_names]
    LOG.info("MuJoCo model of '%s': %d bodies, %d dofs, %d actuators, mass %.4f kg", robot.name, model.nbody,
             model.nv, model.nu, float(np.sum(model.body_mass)))
    return MujocoRobot(robot, model, qpos, qvel, tuple(actuators), columns, contact, rows)


def refuse_world_torques(robot: Robot, actuators: tuple[str, ...]) -> None:
    """Raise where an actuator torques a segment against the world (e.g. the fully actuated
    kneed biped's ankle on a point foot): no physical contact of a point can react it."""
    base = [robot.coordinate_index(BASE_NAMES[b]) for b in robot.description.base]
    for name in actuators:
        spec = robot.description.actuators[name]
        against_world = spec.relative is not None and spec.relative[1] == "world"
        if against_world or np.any(robot.actuators[name].column[base] != 0.0):
            raise RobotModelError(
                f"actuator '{name}' applies a torque against the world (an ankle torque on a point foot), which no "
                "physical contact provides; the rigid model gets it from its pinned stance foot, an engine with "
                "contacts cannot", file=robot.description.path, name=f"actuators.{name}",
                hint="validate the under-actuated cycle (--actuation under) or a robot with feet")


def _parse_urdf(robot: Robot, settings: EngineSettings) -> Any:
    """MjSpec of the URDF without its visual and collision geometry (hzd adds its own)."""
    mj = mujoco_module()
    root = ET.fromstring(robot.urdf_text)
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    try:
        spec = mj.MjSpec.from_string(ET.tostring(root, encoding="unicode"))
    except Exception as error:  # MuJoCo raises plain exceptions for parse errors
        raise EngineError(f"cannot read the URDF of '{robot.name}' ({error})", engine="mujoco") from error
    spec.compiler.fusestatic = False          # keep the URDF's frame links: contact points live on them
    spec.compiler.discardvisual = False       # keep the stick figure (URDF's default drops non-colliding geoms)
    spec.compiler.boundmass = settings.min_mass
    spec.compiler.boundinertia = settings.min_inertia
    return spec


def _add_base(spec: Any, robot: Robot) -> None:
    """The planar base joints on the URDF's root link, in the YAML's order (as hzd's composite joint)."""
    mj = mujoco_module()
    root = spec.worldbody.first_body()
    for b in robot.description.base:
        kind, axis = BASE_JOINTS[b]
        root.add_joint(name=BASE_NAMES[b], type=getattr(mj.mjtJoint, kind), axis=list(axis))


def _lock_and_unlimit(spec: Any, robot: Robot) -> None:
    """Remove the YAML's locked joints (welded at zero, as hzd's reduced model) and every joint limit."""
    mj = mujoco_module()
    for name in robot.description.lock:
        spec.delete(spec.joint(name))
    for joint in spec.joints:
        joint.limited = mj.mjtLimited.mjLIMITED_FALSE
        joint.actfrclimited = mj.mjtLimited.mjLIMITED_FALSE   # torque limits go on the actuators


def _scale_links(spec: Any, robot: Robot, link_scale: dict[str, float]) -> None:
    """Multiply the mass and rotational inertia of the named links (this copy only)."""
    for link, factor in link_scale.items():
        body = spec.body(link)
        if body is None:
            raise RobotModelError(f"cannot scale link '{link}': the URDF has no such link", file=robot.description.path,
                                  name=link, hint=f"links: {', '.join(b.name for b in spec.bodies if b.name != 'world')}")
        body.mass = body.mass * factor
        body.inertia = np.asarray(body.inertia) * factor
        body.fullinertia = np.asarray(body.fullinertia) * factor


def _point_bodies(robot: Robot) -> dict[str, str]:
    """Point role -> URDF link whose origin is the point's frame (a link, or a joint's child link)."""
    root = ET.fromstring(robot.urdf_text)
    links = {link.get("name") for link in root.iter("link")}
    children = {joint.get("name"): joint.find("child").get("link") for joint in root.iter("joint")}
    bodies = {}
    for role, frame in robot.description.points.items():
        body = frame if frame in links else children.get(frame)
        if body is None:
            raise RobotModelError(f"point '{role}' names frame '{frame}', which is neither a link nor a joint of the "
                                  "URDF", file=robot.description.path, name=f"points.{role}")
        bodies[role] = body
    return bodies


def _add_contact_spheres(spec: Any, robot: Robot, bodies: dict[str, str], settings: EngineSettings) -> dict[str, str]:
    """A sphere at every point a contact of the YAML names; returns point role -> geom name."""
    mj = mujoco_module()
    friction = _point_friction(robot)
    neutral = _compile(spec, robot)
    data = mj.MjData(neutral)
    mj.mj_kinematics(neutral, data)
    names = {}
    for role, mu in friction.items():
        body = bodies[role]
        up = data.xmat[neutral.body(body).id].reshape(3, 3).T @ np.array([0.0, 0.0, 1.0])
        names[role] = f"contact_{role}"
        spec.body(body).add_geom(name=names[role], type=mj.mjtGeom.mjGEOM_SPHERE,
                                 size=[settings.contact_radius, 0.0, 0.0], pos=list(settings.contact_radius * up),
                                 friction=[mu, settings.friction_torsion, settings.friction_rolling], condim=3,
                                 priority=1, contype=0, conaffinity=1, density=0.0, rgba=[0.9, 0.3, 0.2, 1.0],
                                 solref=[settings.contact_timeconst, settings.contact_dampratio])
    return names


def _point_friction(robot: Robot) -> dict[str, float]:
    """Point role -> friction coefficient of the contacts at that point (they must agree)."""
    friction: dict[str, float] = {}
    for key, contact in robot.description.contacts.items():
        known = friction.setdefault(contact.point, contact.friction)
        if known != contact.friction:
            raise RobotModelError(f"contacts at point '{contact.point}' give two friction coefficients ({known}, "
                                  f"{contact.friction}); one surface has one", file=robot.description.path,
                                  name=f"contacts.{key}")
    return friction


def _add_springs(spec: Any, robot: Robot) -> None:
    """Each spring-damper tau = K (q_a - q_b) + D (v_a - v_b) as a fixed tendon q_a - q_b of rest length 0."""
    for spring in robot.description.springs:
        tendon = spec.add_tendon(name=f"spring_{spring.name}")
        tendon.wrap_joint(spring.joints[0], 1.0)
        tendon.wrap_joint(spring.joints[1], -1.0)
        tendon.stiffness = [spring.stiffness, 0.0, 0.0]
        tendon.damping = [spring.damping, 0.0, 0.0]
        tendon.springlength = [0.0, 0.0]


def _add_closures(spec: Any, robot: Robot, settings: EngineSettings) -> list[str]:
    """Each closure sum_j c_j q_j = const as a fixed tendon held at a constant length; returns the equality names."""
    mj = mujoco_module()
    names = []
    for closure in robot.description.closures:
        tendon = spec.add_tendon(name=f"closure_{closure.name}")
        for joint, c in closure.coefficients.items():
            tendon.wrap_joint(joint, c)
        names.append(f"closure_{closure.name}")
        spec.add_equality(name=names[-1], type=mj.mjtEq.mjEQ_TENDON, name1=tendon.name,
                          solref=[settings.closure_timeconst, 1.0],
                          solimp=[settings.closure_impedance, settings.closure_impedance, 0.001, 0.5, 2.0])
    return names


def _add_actuators(spec: Any, robot: Robot, actuators: tuple[str, ...], kp: float, kd: float) -> np.ndarray:
    """General actuators with the PD bias of Zhao (54) and the YAML's torque limits; returns B^T (m, nv)."""
    mj = mujoco_module()
    for name in actuators:
        spec_a = robot.description.actuators[name]
        if spec_a.joint is not None:
            target, transmission = spec_a.joint, mj.mjtTrn.mjTRN_JOINT
        else:
            tendon = spec.add_tendon(name=f"actuator_{name}")
            column = robot.actuators[name].column
            for k in np.flatnonzero(column):
                tendon.wrap_joint(robot.coordinates[k], float(column[k]))
            target, transmission = tendon.name, mj.mjtTrn.mjTRN_TENDON
        actuator = spec.add_actuator(name=name, target=target, trntype=transmission)
        actuator.gaintype, actuator.biastype = mj.mjtGain.mjGAIN_FIXED, mj.mjtBias.mjBIAS_AFFINE
        actuator.gainprm[0] = 1.0
        actuator.biasprm[:3] = [0.0, -kp, -kd]
        actuator.ctrllimited = mj.mjtLimited.mjLIMITED_FALSE
        if np.isfinite(spec_a.limit):
            actuator.forcerange = [-spec_a.limit, spec_a.limit]
            actuator.forcelimited = mj.mjtLimited.mjLIMITED_TRUE
    return np.stack([robot.actuators[n].column for n in actuators])


def _compile(spec: Any, robot: Robot) -> Any:
    try:
        return spec.compile()
    except Exception as error:  # MuJoCo's compiler errors are plain exceptions
        raise EngineError(f"cannot compile the model of '{robot.name}' ({error})", engine="mujoco") from error


def _index_maps(model: Any, robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    """qpos and qvel index of each hzd coordinate (joints matched by name)."""
    qpos, qvel = [], []
    for name in robot.coordinates:
        joint = model.joint(name)
        qpos.append(int(model.jnt_qposadr[joint.id]))
        qvel.append(int(model.jnt_dofadr[joint.id]))
    if model.nq != robot.nq:
        raise EngineError(f"the MuJoCo model has {model.nq} coordinates, hzd's {robot.nq}", engine="mujoco")
    return np.array(qpos), np.array(qvel)
