# yaml-language-server: $schema=../../docs/mechanism.schema.json
# The McPherson front corner (../mcpherson_front.yaml) with caster and kingpin inclination among
# the targets: q = 0.5 on both, on top of the file's four. `synthesize` refuses kpi (the per-joint
# fits cannot impose it); the whole-mechanism optimisation takes it:
#   suspopt optimize examples/optimize/mcpherson_steering_targets.yaml
name: mcpherson-front-steering-targets
frame: {x: forward, y: left}
wheel:
  center: [0.0, 750.0, 0.0]
  static: {camber: -0.5, toe: 0.1}
  radius: 300.0
carrier:
  lower_ball_joint: [5.0, 705.0, -135.0]
  strut_lower: [-10.0, 640.0, 120.0]      # where the strut is clamped to the knuckle
  tie_rod_outer: [-140.0, 690.0, -45.0]
reference_point: lower_ball_joint
links:
  - name: strut
    type: strut
    chassis: {top: [-35.0, 575.0, 640.0]}   # the top mount; the axis runs to strut_lower
    carrier: [strut_lower]
  - name: lower_arm
    type: RS
    chassis: {front: [160.0, 360.0, -115.0], rear: [-220.0, 370.0, -100.0]}
    carrier: [lower_ball_joint]
  - name: tie_rod
    type: SS
    chassis: {inner: [-150.0, 340.0, -30.0]}
    carrier: [tie_rod_outer]
travel: {from: -80.0, to: 80.0, step: 1.0}
steering:
  joint: tie_rod.inner
  direction: [0.0, 1.0, 0.0]
  travel: {from: -40.0, to: 40.0, step: 1.0}
dampers:
  - {name: strut_damper, chassis: [-35.0, 575.0, 640.0], on: carrier, point: [-10.0, 640.0, 120.0]}
  - {name: arb_link, chassis: [0.0, 560.0, 140.0], on: lower_arm, point: [0.0, 560.0, -108.0]}
vehicle:
  axle: front
  wheelbase: 2650.0
  cg_height: 540.0
  brake_front_fraction: 0.68
  drive_front_fraction: 1.0
  track: 1500.0
synthesis:
  scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.2, caster: 0.5, kpi: 0.5}
  envelope:
    default: {half_width: [40.0, 40.0, 40.0]}
