# yaml-language-server: $schema=../../docs/mechanism.schema.json
# Identification example: the paper's case (../paper_3link_rear.yaml) with every chassis joint
# moved 20 mm (each in its own direction, (±13.33, ±6.67, ±13.33) mm in some order): a design
# known only to within 20 mm per joint. Fit it to the original's curves:
#   suspopt analyze examples/paper_3link_rear.yaml --out original.csv
#   suspopt optimize examples/identification/paper_3link_rear_shifted.yaml --targets original.csv
# or to the measured-like curves with noise and outliers next to this file:
#   suspopt optimize examples/identification/paper_3link_rear_shifted.yaml \
#     --targets examples/identification/paper_3link_rear_noisy.csv --loss huber --loss-scale 0.2
# The envelopes (±50 mm around the shifted joints) hold the original joints.
name: paper-3link-rear-shifted
frame: {x: forward, y: left}        # z is always up; this is the left rear corner (wheel centre y > 0)
wheel:
  center: [0.0, 600.0, 0.0]         # G_s at design position (assumed)
  axis_point: [0.0, 560.0, 0.0]     # a second point on the spin axis (assumed: zero static toe and camber)
  radius: 260.0                     # r = |G_s K| (assumed)
carrier:                            # points fixed to the wheel carrier, global coordinates at design position (assumed)
  lower_ball_joint: [0.0, 560.0, -90.0]     # M1
  toe_link_outer:   [-70.0, 565.0, -45.0]   # M2
  upper_ball_joint: [0.0, 545.0, 100.0]     # M3
reference_point: lower_ball_joint   # M1: its projections on the carrier axes define G_d and G
links:
  - name: lower_arm
    type: RS
    chassis: {rear: [-145.21, 310.36, -75.87], front: [199.14, 321.04, -49.34]}
    carrier: [lower_ball_joint]
  - name: toe_link
    type: SS
    chassis: {inner: [-133.06, 286.67, -33.47]}
    carrier: [toe_link_outer]
  - name: upper_arm
    type: RS
    chassis: {rear: [-164.74, 309.52, 93.38], front: [203.81, 307.18, 71.23]}
    carrier: [upper_ball_joint]
travel: {from: -80.0, to: 80.0, step: 1.0}   # wheel-centre vertical travel relative to design, mm
synthesis:
  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}   # q_E, q_L, q_gamma, q_delta of the paper
  envelope:                         # where each chassis joint may be placed: a box around its initial position
    default: {half_width: [50.0, 50.0, 50.0]}
