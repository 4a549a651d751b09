# yaml-language-server: $schema=../docs/mechanism.schema.json
# Double wishbone with an SR lower link, left front corner, ISO frame. Illustrative hardpoints.
# The lower link has one ball joint on the chassis and a revolute axis on the carrier side
# (two carrier points); the upper A-arm is RS and the toe link SS.
name: sr-wishbone-front
frame: {x: forward, y: left}
wheel:
  center: [0.0, 760.0, 0.0]
  static: {camber: -0.5, toe: 0.1}
  radius: 290.0
carrier:
  lower_front: [120.0, 700.0, -120.0]
  lower_rear: [-120.0, 700.0, -120.0]
  upper_ball: [0.0, 660.0, 160.0]
  toe_outer: [-140.0, 690.0, -60.0]
reference_point: lower_front
links:
  - {name: lower_link, type: SR, chassis: {inner: [0.0, 300.0, -100.0]}, carrier: [lower_front, lower_rear]}
  - {name: upper_arm, type: RS, chassis: {front: [150.0, 420.0, 180.0], rear: [-150.0, 420.0, 170.0]}, carrier: [upper_ball]}
  - {name: toe_link, type: SS, chassis: {inner: [-160.0, 360.0, -40.0]}, carrier: [toe_outer]}
travel: {from: -80.0, to: 80.0, step: 1.0}
synthesis:
  scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.5}
  envelope:
    default: {half_width: [40.0, 40.0, 40.0]}
