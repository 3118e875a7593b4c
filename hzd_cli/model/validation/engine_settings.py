"""The engine settings of a validation: one set for every robot and gait, never tuned per gait.

Everything MuJoCo-specific that is not in the URDF or the robot YAML is here, with its
reason. hzd's model has rigid contacts and rigid loop closures, so both are as stiff as
MuJoCo allows: a solref time constant of two physics steps (MuJoCo clamps smaller ones) and,
for the closures, MuJoCo's largest impedance (a closure that gives way lets a geared rotor's
reflected inertia drop out of the motor's load, which explicit controller torques then
over-drive). MuJoCo's tuning guide (doc/modeling.rst, MuJoCo 4.2) also recommends elliptic
cones and impratio 10-100 for legged robots whose foot slip matters. The figures a
validation reports (penetration, impact duration, slip) are those of this engine with these
settings; ``hzd validate --contact-timeconst`` and ``--contact-dampratio`` show another
stiffness's or damping's. The measurements behind each choice are in docs/validation.md
(engine settings).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class EngineSettings:
    """Settings of the MuJoCo copy of a robot.

    Attributes:
        timestep: Physics step [s]; MuJoCo asks for solref time constants of at least two
            steps (0.02 s >> 2 x 0.5 ms) and ATRIAS's series springs (about 290 rad/s with
            its leg links) want steps well below their period of 22 ms.
        integrator: ``implicitfast`` (MuJoCo's recommended integrator): the PD law's
            derivative gain and the spring dampers are integrated implicitly, so a
            stiff derivative gain on a light link stays stable.
        contact_radius: Radius of the sphere at every contact point of the YAML [m]; its
            centre lies this far above the point (up as at the neutral configuration), so
            the sphere touches the ground where the rigid model's point does. The rigid
            model's point feet have no size and pivot about a fixed point; a sphere rolls
            (its contact point advances by r dtheta as its link turns) and touches down
            earlier and lifts off later, so the radius is small (docs/validation.md).
        min_mass: Lower bound on every body's mass [kg] (MuJoCo refuses massless moving
            bodies: ATRIAS's rotor and gearbox links carry inertia, no mass).
        min_inertia: Lower bound on every body's principal inertia [kg m^2] (the kneed
            biped's segments are point masses without rotational inertia).
        friction_torsion: MuJoCo's torsional friction of a contact [m] (its default).
        friction_rolling: MuJoCo's rolling friction of a contact [m] (its default).
        contact_timeconst: solref[0] of the contacts [s], at least 2 timesteps.
        contact_dampratio: solref[1] of the contacts, the damping ratio of MuJoCo's reference
            dynamics of a penetration r (MuJoCo's impedance d near 1): r'' = -(2 / timeconst) r' - r / (timeconst
            dampratio)^2.
        closure_timeconst: solref[0] of the loop-closure equalities [s] (damping ratio 1).
        closure_impedance: solimp d (its dmin = dmax) of the loop-closure equalities: the
            fraction of the force that holds a constraint the solver applies at once; MuJoCo's
            largest, since hzd's closures are rigid.
        cone: Friction cone, ``elliptic`` (isotropic Coulomb) or ``pyramidal``.
        impratio: Ratio of frictional to normal constraint impedance (stiffer static friction,
            less creep of a foot below the friction limit).
    """

    timestep: float = 5e-4
    integrator: str = "implicitfast"
    contact_radius: float = 0.001
    min_mass: float = 1e-9
    min_inertia: float = 1e-9
    friction_torsion: float = 0.005
    friction_rolling: float = 0.0001
    contact_timeconst: float = 0.001
    contact_dampratio: float = 1.0
    closure_timeconst: float = 0.001
    closure_impedance: float = 0.9999
    cone: str = "elliptic"
    impratio: float = 10.0
