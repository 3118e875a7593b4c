# ODRI Bolt from example-robot-data 6.0, reduced to the sagittal plane: the hip ab/adduction
# joints (HAA) are locked at zero, leaving a kneed point-foot biped with a base body.
# Sources and checks: README.md. Format: docs/robots.md.
name: bolt
description: >-
  ODRI Bolt (1.25 kg point-foot biped, example-robot-data bolt_description) in the sagittal
  plane: base link with planar x, z, pitch; hip (HFE) and knee (KFE) flexion joints per leg.
urdf: {example_robot_data: bolt_description/robots/bolt.urdf}
subject: ../../data/subject_mean.csv  # the human reference hzd optimize uses without --subject
optimize:                    # hzd optimize's defaults for Bolt (README.md: why); flags win
  method: collocation        # torque bounds (2.7 N m) and ground forces at every point; Theorem 1 has neither
  outputs: p_hip,m_nsl,theta_sk,theta_nsk,theta_tor   # four actuators, four outputs: the legs' three and the base upright
  intervals: 24              # Hermite-Simpson intervals: the design is the simulated step to 5e-3 (README.md)
base: [x, z, pitch]          # base_link: x forward (the HAA axis), z up; pitch counter-clockwise
lock: [FL_HAA, FR_HAA]
sides: {stance: FL, swing: FR}
points:
  torso_top: base_link       # the base's origin, 0.0386 m straight above the hip axis
  hip: FL_HFE                # both HFE axes pass through the same sagittal point (x 0, z -0.0386)
  stance_knee: "{stance}_KFE"
  swing_knee: "{swing}_KFE"
  stance_ankle: "{stance}_FOOT"
  swing_ankle: "{swing}_FOOT"
segments:                    # [upper, lower]: pitch from the downward vertical, lower end ahead positive
  torso: [torso_top, hip]            # the base: positive when it leans back (theta_tor)
  stance_thigh: [hip, stance_knee]   # = base pitch - HFE (the URDF's HFE axis is +y)
  stance_shank: [stance_knee, stance_ankle]
  swing_thigh: [hip, swing_knee]
  swing_shank: [swing_knee, swing_ankle]
lengths:
  thigh: [hip, stance_knee]
  shank: [stance_knee, stance_ankle]
contacts:
  stance_foot: {point: stance_ankle, type: point, friction: 0.8}
  swing_foot: {point: swing_ankle, type: point, friction: 0.8}
actuators:                   # ODRI actuator module: 0.025 N m/A x 9 x 12 A = 2.7 N m
  stance_hip: {joint: "{stance}_HFE", limit: 2.7}
  swing_hip: {joint: "{swing}_HFE", limit: 2.7}
  stance_knee: {joint: "{stance}_KFE", limit: 2.7}
  swing_knee: {joint: "{swing}_KFE", limit: 2.7}
relabel:                     # both legs' HFE and KFE axes are +y: a plain swap, no negation
  swap: [["{stance}_HFE", "{swing}_HFE"], ["{stance}_KFE", "{swing}_KFE"]]
guard_seed:                  # foot strike: stance thigh pitch -0.3, swing thigh 0.4, knees 0.1 (mirror images)
  "{stance}_HFE": 0.30
  "{stance}_KFE": 0.10
  "{swing}_HFE": -0.40
  "{swing}_KFE": 0.10
hybrid:                      # one domain; point feet: 7 - 2 = 5 > 4 actuators: under-actuated
  under:
    - name: single_support
      contacts: [stance_foot]
      actuators: [stance_hip, swing_hip, stance_knee, swing_knee]
      guard: {height: swing_ankle}
      reset: {impact: [swing_foot], relabel: true}
