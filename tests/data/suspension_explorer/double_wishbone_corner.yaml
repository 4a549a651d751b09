# A hand-written suspension-explorer corner: the left corner of examples/pushrod_axle.yaml
# raised by 317 mm, sprung directly by a coil-over on the lower wishbone, with a wheel offset of
# 20 mm (ET: the centre plane 20 mm inboard of the hub face) and a camber shim at its design
# thickness.
type: double_wishbone
side: left
name: "double wishbone corner"
version: "0.0.1"
units: millimeters
actuation:
  type: direct
  mount: lower_wishbone
spring:
  type: coilover
hardpoints:
  lower_wishbone_inboard_front: {x: 148, y: 320, z: 223}
  lower_wishbone_inboard_rear: {x: -251, y: 320, z: 237}
  lower_wishbone_outboard: {x: 13, y: 737, z: 172}
  upper_wishbone_inboard_front: {x: 122, y: 435, z: 547}
  upper_wishbone_inboard_rear: {x: -105, y: 435, z: 513}
  upper_wishbone_outboard: {x: -25, y: 680, z: 479}
  trackrod_inboard: {x: -150, y: 380, z: 279}
  trackrod_outboard: {x: -137, y: 690, z: 229}
  axle_inboard: {x: 0, y: 668.00974759907, z: 318.396218033915}
  axle_outboard: {x: 0, y: 788, z: 317}
  strut_top: {x: 0, y: 560, z: 737}
  strut_bottom: {x: 0, y: 600, z: 212}
config:
  steering:
    type: rack
  wheel:
    offset: 20
    tire:
      aspect_ratio: 0.45   # 225/45 R17: 317.15 mm nominal radius
      section_width: 225
      rim_diameter: 17     # inches
  cg_position: {x: -1200, y: 0, z: 520}
  wheelbase: 2700.0
  opposite_axle_axis_height: 300.0
  front_brake_bias: 0.65
  driven_axle: rear
  axle_position: front
  camber_shim:
    shim_face_point_a: {x: -25, y: 680, z: 489}
    shim_face_point_b: {x: -25, y: 680, z: 469}
    shim_face_normal: {x: 0, y: 1, z: 0}
    design_thickness: 3.0
    setup_thickness: 3.0
