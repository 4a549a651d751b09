# yaml-language-server: $schema=../docs/mechanism.schema.json
# Planar parallelogram double wishbone: equal, parallel arms in the YZ plane and a toe link parallel
# to them. The carrier translates on a circle of radius 400 mm without rotating, so camber and toe
# are constant and the wheel centre follows y = 350 + sqrt(400² − dz²), dL = 0: an exact test case.
name: parallelogram-wishbone
frame: {x: forward, y: left}
wheel:
  center: [0.0, 750.0, 0.0]
  axis_point: [0.0, 700.0, 0.0]
  radius: 300.0
carrier:
  lower_ball: [0.0, 700.0, -100.0]
  upper_ball: [0.0, 700.0, 100.0]
  toe_outer: [-150.0, 700.0, 0.0]
links:
  - {name: lower_arm, type: RS, chassis: {front: [100.0, 300.0, -100.0], rear: [-100.0, 300.0, -100.0]}, carrier: [lower_ball]}
  - {name: upper_arm, type: RS, chassis: {front: [100.0, 300.0, 100.0], rear: [-100.0, 300.0, 100.0]}, carrier: [upper_ball]}
  - {name: toe_link, type: SS, chassis: {inner: [-150.0, 300.0, 0.0]}, carrier: [toe_outer]}
travel: {from: -80.0, to: 80.0, step: 1.0}
