# A hand-written suspension-explorer axle (its YAML format, ISO 8855, the origin on the road):
# the left corner of examples/pushrod_axle.yaml raised by 317 mm, mirrored to the right, with a
# pushrod on the lower wishbone, a rocker with a coil-over, a U-bar on the rockers and a heave
# link between them.
type: double_wishbone
scope: axle
name: "pushrod axle, imported"
version: "0.0.1"
units: millimeters

vehicle_config:
  cg_position: {x: -1200, y: 0, z: 520}
  wheelbase: 2700.0
  opposite_axle_axis_height: 300.0
  front_brake_bias: 0.65
  driven_axle: rear

axle_config:
  axle_position: front
  steering:
    type: rack
  actuation:
    type: pushrod_rocker
    mount: lower_wishbone
  spring:
    type: coilover
  anti_roll:
    type: u_bar
  heave_link:
    type: rocker_to_rocker
  wheel:
    offset: 0
    tire:
      aspect_ratio: 0.45   # 225/45 R17: 317.15 mm nominal radius
      section_width: 225
      rim_diameter: 17     # inches

hardpoints:
  left:
    lower_wishbone_inboard_front: {x: 148, y: 320, z: 223}
    lower_wishbone_inboard_rear: {x: -251, y: 320, z: 237}
    lower_wishbone_outboard: {x: 13, y: 737, z: 172}
    upper_wishbone_inboard_front: {x: 122, y: 435, z: 547}
    upper_wishbone_inboard_rear: {x: -105, y: 435, z: 513}
    upper_wishbone_outboard: {x: -25, y: 680, z: 479}
    trackrod_inboard: {x: -150, y: 380, z: 279}
    trackrod_outboard: {x: -137, y: 690, z: 229}
    axle_inboard: {x: 0, y: 668.00974759907, z: 318.396218033915}
    axle_outboard: {x: 0, y: 768, z: 317}
    pushrod_outboard: {x: 0, y: 680, z: 192}
    pushrod_inboard: {x: 0, y: 400, z: 647}
    rocker_axis_a: {x: -40, y: 330, z: 617}
    rocker_axis_b: {x: 40, y: 330, z: 617}
    strut_top: {x: 0, y: 80, z: 677}
    strut_bottom: {x: 0, y: 330, z: 697}
    droplink_rocker: {x: -40, y: 390, z: 617}
    droplink_u_bar: {x: -40, y: 390, z: 517}
    heave_link_rocker: {x: 30, y: 330, z: 557}
  center:
    arb_u_bar_axis_a: {x: -140, y: 390, z: 517}
    arb_u_bar_axis_b: {x: -140, y: -390, z: 517}
