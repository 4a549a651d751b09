# A hand-written suspension-explorer axle with both corners written out (the right one the
# left's mirror), pushrods on the uprights' lower wishbones, torsion bars on the rockers and no
# anti-roll bar; its brake and drive split are not given (suspopt import --brake-front,
# --drive-front).
type: double_wishbone
scope: axle
name: "explicit axle"
units: millimeters
vehicle_config:
  cg_position: {x: -1200, y: 0, z: 520}
  wheelbase: 2700.0
axle_config:
  axle_position: front
  steering: {type: rack}
  actuation: {type: pushrod_rocker, mount: lower_wishbone}
  spring: {type: torsion_bar}
  anti_roll: {type: none}
  heave_link: {type: none}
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
  right:
    lower_wishbone_inboard_front: {x: 148, y: -320, z: 223}
    lower_wishbone_inboard_rear: {x: -251, y: -320, z: 237}
    lower_wishbone_outboard: {x: 13, y: -737, z: 172}
    upper_wishbone_inboard_front: {x: 122, y: -435, z: 547}
    upper_wishbone_inboard_rear: {x: -105, y: -435, z: 513}
    upper_wishbone_outboard: {x: -25, y: -680, z: 479}
    trackrod_inboard: {x: -150, y: -380, z: 279}
    trackrod_outboard: {x: -137, y: -690, z: 229}
    axle_inboard: {x: 0, y: -668.00974759907, z: 318.396218033915}
    axle_outboard: {x: 0, y: -768, z: 317}
    pushrod_outboard: {x: 0, y: -680, z: 192}
    pushrod_inboard: {x: 0, y: -400, z: 647}
    rocker_axis_a: {x: -40, y: -330, z: 617}
    rocker_axis_b: {x: 40, y: -330, z: 617}
