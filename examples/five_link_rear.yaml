# yaml-language-server: $schema=../docs/mechanism.schema.json
# Five-link rear suspension (5 x SS), left rear corner, ISO frame. Illustrative hardpoints of a
# generic multi-link layout (not a published design): two lower links, two upper links, a toe link.
name: five-link-rear
frame: {x: forward, y: left}
wheel:
  center: [0.0, 750.0, 0.0]
  static: {camber: -1.0, toe: 0.2}
  radius: 310.0
carrier:
  lower_front_outer: [80.0, 700.0, -110.0]
  lower_rear_outer: [-80.0, 700.0, -110.0]
  upper_front_outer: [60.0, 660.0, 150.0]
  upper_rear_outer: [-60.0, 660.0, 150.0]
  toe_outer: [-150.0, 690.0, -40.0]
reference_point: lower_front_outer
links:
  - {name: lower_front, type: SS, chassis: {inner: [150.0, 350.0, -120.0]}, carrier: [lower_front_outer]}
  - {name: lower_rear, type: SS, chassis: {inner: [-200.0, 350.0, -100.0]}, carrier: [lower_rear_outer]}
  - {name: upper_front, type: SS, chassis: {inner: [160.0, 420.0, 170.0]}, carrier: [upper_front_outer]}
  - {name: upper_rear, type: SS, chassis: {inner: [-180.0, 420.0, 160.0]}, carrier: [upper_rear_outer]}
  - {name: toe_link, type: SS, chassis: {inner: [-170.0, 380.0, -30.0]}, carrier: [toe_outer]}
travel: {from: -80.0, to: 80.0, step: 1.0}
synthesis:
  scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.5}
  envelope:
    default: {half_width: [40.0, 40.0, 40.0]}
