# yaml-language-server: $schema=../docs/mechanism.schema.json
# A MacPherson front axle (docs/axles.md): the corner of mcpherson_front.yaml on the left, mirrored
# to the right; one rack steers both wheels, the strut holds the coil spring, and a U-bar anti-roll
# bar behind the axle is worked by drop links from the struts.
name: mcpherson-axle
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
  - {name: strut_damper, chassis: [-35.0, 575.0, 640.0], on: carrier, point: [-10.0, 640.0, 120.0],
     rate: 30.0}   # the coil spring on the strut, N/mm
vehicle:
  axle: front
  wheelbase: 2650.0
  cg_height: 540.0
  brake_front_fraction: 0.68
  drive_front_fraction: 1.0
  track: 1500.0
axle:
  right: mirror
  anti_roll_bar:
    name: arb
    axis: [[-210.0, 630.0, -60.0], [-210.0, -630.0, -60.0]]   # the bar's bearings
    left:
      arm: [-10.0, 630.0, -60.0]                               # the arm's end, 200 mm ahead
      drop_link: {on: carrier, point: [-10.0, 630.0, 60.0]}    # from the strut
    rate: 12.0                                                 # N·m per degree of twist
