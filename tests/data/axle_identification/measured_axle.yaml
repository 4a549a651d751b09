# yaml-language-server: $schema=../docs/mechanism.schema.json
# The measured axle of docs/axles.md "Identifying an axle": pushrod_axle.yaml with two joints moved
# (lower_arm.rear, drag_link.rack); bump.csv and roll.csv are its analyze --out tables, eight columns kept.
# A front axle (docs/axles.md): the pushrod corner of pushrod_front.yaml on the left, mirrored to
# the right; one rack steers both wheels, a U-bar anti-roll bar is worked by drop links from the
# rockers, and a heave link joins the two rockers.
name: pushrod-axle
frame: {x: forward, y: left}
wheel:
  center: [0.0, 768.0, 0.0]
  static: {camber: 0.8, toe: 0.0}   # conventional signs: camber + = top leans outboard, toe + = toe-in
  radius: 285.0
carrier:
  lower_ball_joint: [13.0, 737.0, -145.0]   # C
  upper_ball_joint: [-25.0, 680.0, 162.0]   # F
  drag_link_outer:  [-137.0, 690.0, -88.0]  # Q
reference_point: lower_ball_joint
links:
  - name: lower_arm
    type: RS
    chassis: {rear: [-251.0, 322.0, -77.0], front: [148.0, 320.0, -94.0]}   # A, B
    carrier: [lower_ball_joint]
  - name: upper_arm
    type: RS
    chassis: {rear: [-105.0, 435.0, 196.0], front: [122.0, 435.0, 230.0]}   # D, E
    carrier: [upper_ball_joint]
  - name: drag_link
    type: SS
    chassis: {rack: [-151.5, 381.0, -36.0]}   # R
    carrier: [drag_link_outer]
travel: {from: -60.0, to: 60.0, step: 1.0}
# The blocks below are ours: a rack that moves the drag link's inner joint sideways, a mid-size
# car, and the spring's actuation through a pushrod and a rocker instead of a coil-over on the arm.
steering:
  joint: drag_link.rack
  direction: [0.0, 1.0, 0.0]
  travel: {from: -40.0, to: 40.0, step: 1.0}
rockers:                                # rocker_angle_deg, rocker_angle_rate_deg_per_mm
  - name: rocker
    axis: [[-40.0, 330.0, 300.0], [40.0, 330.0, 300.0]]   # its pivot, on the chassis
    rod: {on: lower_arm, point: [0.0, 680.0, -125.0], rocker_point: [0.0, 400.0, 330.0]}
dampers:                                # coilover_length_mm, _motion_ratio, _wheel_rate_n_per_mm
  - {name: coilover, chassis: [0.0, 80.0, 360.0], on: rocker, point: [0.0, 330.0, 380.0],
     rate: 60.0}   # N/mm
vehicle:
  axle: front
  wheelbase: 2700.0
  cg_height: 520.0
  brake_front_fraction: 0.65
  drive_front_fraction: 0.0
  track: 1536.0
axle:
  right: mirror                         # the right corner: the left one mirrored through y = 0
  anti_roll_bar:                        # arb_twist_deg, roll_stiffness_nm_per_deg
    name: arb
    axis: [[-140.0, 390.0, 200.0], [-140.0, -390.0, 200.0]]   # the bar's bearings
    left:
      arm: [-40.0, 390.0, 200.0]                              # the arm's end
      drop_link: {on: rocker, point: [-40.0, 390.0, 300.0]}   # to the rocker
    rate: 20.0                          # N·m per degree of twist
  heave_link:                           # heave_link_length_mm
    name: heave_link
    left: {on: rocker, point: [30.0, 330.0, 240.0]}   # the right end: its mirror
