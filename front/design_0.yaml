# design 0 of the Pareto front of suspopt pareto
name: pushrod-axle
frame: {x: forward, y: left}
wheel:
  center: [0, 768, 0]
  static: {camber: 0.8, toe: 0}
  radius: 285
carrier:
  lower_ball_joint: [13, 737, -145]
  upper_ball_joint: [-25, 680, 162]
  drag_link_outer: [-137, 690, -88]
reference_point: lower_ball_joint
links:
  - name: lower_arm
    type: RS
    chassis:
      rear: [-251, 320, -80]
      front: [148, 320, -94]
    carrier: [lower_ball_joint]
  - name: upper_arm
    type: RS
    chassis:
      rear: [-105, 435, 196]
      front: [122, 435, 230]
    carrier: [upper_ball_joint]
  - name: drag_link
    type: SS
    chassis:
      rack: [-150, 380, -38]
    carrier: [drag_link_outer]
travel: {from: -60, to: 60, step: 1}
steering:
  joint: drag_link.rack
  direction: [0, 1, 0]
  travel: {from: -40, to: 40, step: 1}
rockers:
  - name: rocker
    axis: [[-20, 319.445855497, 280], [57.7488903263, 326.731658671, 307.333705972]]
    rod: {on: lower_arm, point: [20, 660, -139.466354442], rocker_point: [-0.511026190031, 420, 318.323560992]}
dampers:
  - {name: coilover, chassis: [0, 80, 360], on: rocker, point: [0, 330, 380], rate: 60}
vehicle:
  axle: front
  wheelbase: 2700
  cg_height: 520
  brake_front_fraction: 0.65
  drive_front_fraction: 0
  track: 1536
axle:
  right: mirror
  anti_roll_bar:
    name: arb
    axis: [[-140, 390, 200], [-140, -390, 200]]
    left:
      arm: [-40, 390, 200]
      drop_link: {on: rocker, point: [-40, 390, 300]}
    rate: 20
  heave_link:
    name: heave_link
    left: {on: rocker, point: [30, 330, 240]}
