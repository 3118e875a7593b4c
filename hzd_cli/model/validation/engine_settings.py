"""The engine settings of a validation: one set for every robot and gait, never tuned per gait.

Everything MuJoCo-specific that is not in the URDF or the robot YAML is here, with its
reason. hzd's model has rigid contacts and rigid loop closures, so both are as stiff as
MuJoCo allows: a solref time constant of two physics steps (MuJoCo clamps smaller ones).
MuJoCo's own default, 0.02 s, is "roughly speaking, a hard rubber surface" (its tuning
guide, doc/modeling.rst, MuJoCo 4.2), which also recommends elliptic cones and impratio
10-100 for legged robots whose foot slip matters. Measured on the shipped gaits before
this choice (docs/validation.md): at 0.02 s AMBER2's toe sank 38 mm under its ankle torque,
its steps slowed from 0.55 s to 1.11 s and its toe slid 10 mm in step 4; at 0.005 s (the
guide's range for rigid contacts) AMBER2 walked, but ATRIAS's light point feet sank 17 mm
and slid 10 mm in step 4 (MuJoCo's soft-contact penetration grows with the unconstrained
acceleration, large for a light foot between stiff springs); at 0.001 s no foot sinks
more than 2 mm. ATRIAS's
gear closures, which couple a 0.0029 kg m^2 gearbox to a rotor reflected as 3.75 kg m^2,
slipped by 0.5 rad of rotor angle within 0.2 s at 0.005 s, by 0.02 rad at 0.001 s; over a
walk by 0.39 rad at 0.001 s with MuJoCo's default impedance (solimp 0.9-0.95, which leaves
5-10 % of the force that holds a constraint to its reference spring), by 0.05 rad at the
closures' impedance of 0.9999. A closure that gives way turns the 3.75 kg m^2 the motor
torque should accelerate into the 0.0029 kg m^2 gearbox for a millisecond: PD tracking,
whose damping the integrator treats implicitly, does not notice, but the human-inspired
controller (explicit torques computed for the rigid gear) saturated every motor and
stumbled in step 2 at 0.9-0.95, and walked at 0.9999 (docs/validation.md). The
figures a validation reports (penetration, impact duration, slip) are those of this engine
with these settings; ``hzd validate --contact-timeconst`` shows another stiffness's.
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
            model's point feet have no size and pivot about a fixed point; a sphere rolls,
            its contact point advancing by r dtheta as its link turns through dtheta, and
            lies r (1 - cos theta) below the point at a link pitch theta, touching down
            earlier and lifting off later (ATRIAS's lower leg turns through 0.57 rad a
            step, strikes at -0.33 rad and leaves at -0.91 rad: 2.9 mm of rolling, 0.28 mm
            and 1.9 mm at the former 5 mm, which shortened its steps by 6 % in 10 steps
            under the human-inspired controller; 1 mm and 0.2 mm agree within 0.15 %,
            docs/validation.md).
        min_mass: Lower bound on every body's mass [kg] (MuJoCo refuses massless moving
            bodies: ATRIAS's rotor and gearbox links carry inertia, no mass).
        min_inertia: Lower bound on every body's principal inertia [kg m^2] (the kneed
            biped's segments are point masses without rotational inertia).
        friction_torsion: MuJoCo's torsional friction of a contact [m] (its default).
        friction_rolling: MuJoCo's rolling friction of a contact [m] (its default).
        contact_timeconst: solref[0] of the contacts [s] (damping ratio 1), at least 2 timesteps.
        closure_timeconst: solref[0] of the loop-closure equalities [s] (damping ratio 1).
        closure_impedance: solimp d (its dmin = dmax) of the loop-closure equalities: the
            fraction of the force that holds a constraint the solver applies at once; MuJoCo's
            largest, since hzd's closures are rigid (its default 0.9-0.95 let ATRIAS's gears slip).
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
    closure_timeconst: float = 0.001
    closure_impedance: float = 0.9999
    cone: str = "elliptic"
    impratio: float = 10.0
