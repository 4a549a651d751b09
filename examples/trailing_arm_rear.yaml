# yaml-language-server: $schema=../docs/mechanism.schema.json
# Trailing arm with a toe link (RR + SS), left rear corner, ISO frame. Illustrative hardpoints.
# The arm pivots on the chassis about the axis front-inner/front-outer (R on the chassis side) and
# carries the wheel carrier on a near-vertical axis through two carrier points (R on the carrier
# side); the toe link, running forward to the arm's pivot axis, fixes the carrier's rotation about
# that axis.
name: trailing-arm-rear
frame: {x: forward, y: left}
wheel:
  center: [0.0, 700.0, 0.0]
  axis_point: [0.0, 650.0, 0.0]
  radius: 300.0
carrier:
  arm_upper: [30.0, 640.0, 90.0]
  arm_lower: [30.0, 645.0, -90.0]
  toe_outer: [30.0, 560.0, 0.0]
reference_point: arm_lower
links:
  - name: trailing_arm
    type: RR
    chassis: {inner: [450.0, 380.0, 10.0], outer: [430.0, 560.0, 15.0]}
    carrier: [arm_upper, arm_lower]
  - name: toe_link
    type: SS
    chassis: {inner: [440.0, 470.0, 12.5]}   # on the arm's pivot axis: little bump steer
    carrier: [toe_outer]
travel: {from: -80.0, to: 80.0, step: 1.0}
synthesis:
  scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.5}
  envelope:
    default: {half_width: [40.0, 40.0, 40.0]}
