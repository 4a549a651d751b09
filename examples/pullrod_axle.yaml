# yaml-language-server: $schema=../docs/mechanism.schema.json
# A pullrod axle (docs/axles.md): the double wishbone corner of double_wishbone_front.yaml with a
# pullrod from the upper arm to a rocker low on the chassis, mirrored to the right; the coil-over
# lies across the car from the rocker, a T-bar anti-roll bar is worked by drop links from the
# rockers, and a heave link joins the two rockers.
name: pullrod-axle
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
    chassis: {rear: [-251.0, 320.0, -80.0], front: [148.0, 320.0, -94.0]}   # A, B
    carrier: [lower_ball_joint]
  - name: upper_arm
    type: RS
    chassis: {rear: [-105.0, 435.0, 196.0], front: [122.0, 435.0, 230.0]}   # D, E
    carrier: [upper_ball_joint]
  - name: drag_link
    type: SS
    chassis: {rack: [-150.0, 380.0, -38.0]}   # R
    carrier: [drag_link_outer]
travel: {from: -60.0, to: 60.0, step: 1.0}
steering:
  joint: drag_link.rack
  direction: [0.0, 1.0, 0.0]
  travel: {from: -40.0, to: 40.0, step: 1.0}
rockers:
  - name: rocker
    axis: [[-40.0, 330.0, -40.0], [40.0, 330.0, -40.0]]     # low on the chassis
    rod: {on: upper_arm, point: [0.0, 640.0, 175.0], rocker_point: [0.0, 304.2, 14.2]}
dampers:
  - {name: coilover, chassis: [0.0, 80.0, 30.0], on: rocker, point: [0.0, 330.0, 20.0],
     rate: 60.0}   # N/mm
vehicle:
  axle: front
  wheelbase: 2700.0
  cg_height: 520.0
  brake_front_fraction: 0.65
  drive_front_fraction: 0.0
  track: 1536.0
axle:
  right: mirror
  t_bar:                                # t_bar_twist_deg, t_bar_heave_angle_deg
    name: t_bar
    pivot: [-240.0, 0.0, -160.0]        # the stem's pivot, on the car's centre plane
    left:
      end: [-40.0, 400.0, -160.0]                            # the crossbar's end
      drop_link: {on: rocker, point: [-40.0, 400.0, -40.0]}  # up to the rocker
    rate: 400.0                         # N·m per degree of twist
  heave_link:
    name: heave_link
    left: {on: rocker, point: [30.0, 330.0, 20.0]}
