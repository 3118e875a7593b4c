"""The kneed point-foot biped of Ames 2011 Fig. 1, generated from anthropometrics.

Masses follow Winter's segment fractions of body mass M (Winter 1990, Table 3.1, the
fractions that reproduce Ames Fig. 2(b) and Jiang Table I): hip (HAT) m_h = 0.678 M,
thigh m_t = 0.100 M, calf with foot m_c = 0.061 M. Two placements:

* ``ames`` (default): m_h at the hip, m_t and m_c as point masses at the midpoints of
  thigh and calf, no rotational inertia: the model of Ames Fig. 1(b), under which the
  published Table 2 parameters satisfy (C1)-(C2);
* ``winter``: Winter's centres of mass (thigh 0.433 L_t below the hip, leg+foot
  0.606 L_c below the knee) and radii of gyration about them (0.323 L_t, 0.416 L_c).

The URDF (built and checked with yourdfpy) has a hip link carried by a planar base
(x, z) without pitch, the thighs hinged to it by their absolute pitch (axis -y, so a
positive angle puts the knee ahead of the hip) and knees with axis +y (flexion
positive), and a frame ``<side>_foot`` at each point foot.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import yourdfpy

from hzd_cli.errors import InputDataError
from hzd_cli.human.subject import Subject

#: Winter's segment fractions of body mass (HAT, thigh, leg + foot).
MASS_FRACTIONS = {"hip": 0.678, "thigh": 0.100, "calf": 0.061}
#: Winter's centre-of-mass positions from the proximal joint and radii of gyration about
#: the centre of mass, as fractions of segment length (thigh; leg and foot).
WINTER_COM = {"thigh": 0.433, "calf": 0.606}
WINTER_GYRATION = {"thigh": 0.323, "calf": 0.416}


@dataclass(frozen=True)
class KneedBipedParameters:
    """Masses [kg] and lengths [m] of the kneed biped (Ames Fig. 1(b), Fig. 2(b)).

    Attributes:
        name: Name of the parameter set (subject).
        m_hip: Mass at the hip m_h.
        m_thigh: Mass of each thigh m_t.
        m_calf: Mass of each calf (with foot) m_c.
        thigh: Thigh length L_t.
        calf: Calf length L_c.
        placement: ``ames`` (point masses at midpoints) or ``winter``.
        source: Where the numbers come from.
    """

    name: str
    m_hip: float
    m_thigh: float
    m_calf: float
    thigh: float
    calf: float
    placement: str = "ames"
    source: str = ""

    @classmethod
    def of_subject(cls, subject: Subject, placement: str = "ames") -> "KneedBipedParameters":
        """Parameters from a subject file: its lengths and Winter's fractions of its mass."""
        m = subject.mass
        return cls(subject.name, MASS_FRACTIONS["hip"] * m, MASS_FRACTIONS["thigh"] * m,
                   MASS_FRACTIONS["calf"] * m, subject.thigh_length, subject.calf_length, placement,
                   f"{subject.path}: lengths from the markers, masses {MASS_FRACTIONS} x "
                   f"{m:g} kg ({subject.metadata.get('mass_source', '?')})")

    def with_placement(self, placement: str) -> "KneedBipedParameters":
        return KneedBipedParameters(**{**asdict(self), "placement": placement})


def kneed_biped_urdf(p: KneedBipedParameters) -> str:
    """URDF text of the kneed biped with parameters ``p`` (validated with yourdfpy)."""
    if p.placement not in ("ames", "winter"):
        raise ValueError(f"unknown placement {p.placement!r}")
    for field, value in (("thigh", p.thigh), ("calf", p.calf), ("m_hip", p.m_hip), ("m_thigh", p.m_thigh),
                         ("m_calf", p.m_calf)):
        if not (np.isfinite(value) and value > 0):
            raise InputDataError(f"kneed biped parameter {field} = {value!r} must be positive", file=p.name)
    links = [yourdfpy.Link("hip", inertial=_point_mass(p.m_hip, 0.0, 0.0))]
    joints = []
    for side in ("left", "right"):
        links += [yourdfpy.Link(f"{side}_thigh_link", inertial=_segment(p, "thigh")),
                  yourdfpy.Link(f"{side}_shank_link", inertial=_segment(p, "calf")),
                  yourdfpy.Link(f"{side}_foot")]
        joints += [
            _revolute(f"{side}_thigh_pitch", "hip", f"{side}_thigh_link", 0.0, (0.0, -1.0, 0.0)),
            _revolute(f"{side}_knee", f"{side}_thigh_link", f"{side}_shank_link", -p.thigh, (0.0, 1.0, 0.0)),
            yourdfpy.Joint(f"{side}_foot_fixed", "fixed", f"{side}_shank_link", f"{side}_foot",
                           origin=_translation(-p.calf)),
        ]
    robot = yourdfpy.Robot(name=f"kneed_biped_{p.name}", links=links, joints=joints)
    urdf = yourdfpy.URDF(robot=robot, build_scene_graph=True, load_meshes=False)
    if not urdf.validate():
        raise RuntimeError(f"generated URDF is invalid: {urdf.errors}")
    text = urdf.write_xml_string()
    return text.decode() if isinstance(text, bytes) else text


def _translation(z: float) -> np.ndarray:
    origin = np.eye(4)
    origin[2, 3] = z
    return origin


def _point_mass(mass: float, z: float, inertia_yy: float) -> yourdfpy.Inertial:
    inertia = np.diag([inertia_yy, inertia_yy, 0.0])
    return yourdfpy.Inertial(origin=_translation(z), mass=mass, inertia=inertia)


def _segment(p: KneedBipedParameters, segment: str) -> yourdfpy.Inertial:
    length = p.thigh if segment == "thigh" else p.calf
    mass = p.m_thigh if segment == "thigh" else p.m_calf
    if p.placement == "ames":
        return _point_mass(mass, -0.5 * length, 0.0)
    return _point_mass(mass, -WINTER_COM[segment] * length, mass * (WINTER_GYRATION[segment] * length) ** 2)


def _revolute(name: str, parent: str, child: str, z: float, axis: tuple[float, float, float]) -> yourdfpy.Joint:
    return yourdfpy.Joint(name, "revolute", parent, child, origin=_translation(z), axis=np.array(axis),
                          limit=yourdfpy.Limit(effort=1e4, velocity=100.0, lower=-np.pi, upper=np.pi))
