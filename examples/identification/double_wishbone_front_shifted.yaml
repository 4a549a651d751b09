# yaml-language-server: $schema=../../docs/mechanism.schema.json
# Identification example: the double wishbone front corner (../double_wishbone_front.yaml) with
# every chassis joint moved 20 mm (each in its own direction, (±13.33, ±6.67, ±13.33) mm in some
# order): hardpoints known only to within 20 mm. Fit them to the original's curves, here with
# noise and gross outliers (examples/identification/README.md):
#   suspopt optimize examples/identification/double_wishbone_front_shifted.yaml \
#     --targets examples/identification/double_wishbone_front_noisy.csv --loss huber --loss-scale 0.2
name: double-wishbone-front-shifted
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
    chassis: {rear: [-237.67, 326.67, -93.33], front: [141.33, 333.33, -80.67]}
    carrier: [lower_ball_joint]
  - name: upper_arm
    type: RS
    chassis: {rear: [-118.33, 428.33, 209.33], front: [128.67, 421.67, 216.67]}
    carrier: [upper_ball_joint]
  - name: drag_link
    type: SS
    chassis: {rack: [-136.67, 366.67, -31.33]}
    carrier: [drag_link_outer]
travel: {from: -60.0, to: 60.0, step: 1.0}
steering:
  joint: drag_link.rack
  direction: [0.0, 1.0, 0.0]
  travel: {from: -40.0, to: 40.0, step: 1.0}
dampers:
  - {name: coilover, chassis: [-20.0, 520.0, 420.0], on: lower_arm, point: [-20.0, 600.0, -95.0]}
vehicle:
  axle: front
  wheelbase: 2700.0
  cg_height: 520.0
  brake_front_fraction: 0.65
  drive_front_fraction: 0.0
  track: 1536.0
synthesis:
  scale: {track: 1.0, wheelbase: 1.0, camber: 1.0, toe: 1.0}   # not used with --targets
  envelope:                     # the original joints lie 20 mm from the shifted ones
    default: {half_width: [50.0, 50.0, 50.0]}
