# A hand-written suspension-explorer MacPherson corner (the geometry of
# examples/mcpherson_front.yaml raised by 317 mm), without vehicle data.
type: macpherson
side: left
name: "macpherson corner"
units: millimeters
hardpoints:
  lower_wishbone_inboard_front: {x: 160, y: 360, z: 202}
  lower_wishbone_inboard_rear: {x: -220, y: 370, z: 217}
  lower_wishbone_outboard: {x: 5, y: 705, z: 182}
  strut_top: {x: -35, y: 575, z: 957}
  strut_bottom: {x: -10, y: 640, z: 437}
  trackrod_inboard: {x: -150, y: 340, z: 287}
  trackrod_outboard: {x: -140, y: 690, z: 272}
  axle_inboard: {x: 0, y: 650, z: 318.2}
  axle_outboard: {x: 0, y: 750, z: 317}
config:
  steering: {type: rack}
  wheel:
    offset: 0
    tire:
      aspect_ratio: 0.45   # 225/45 R17: 317.15 mm nominal radius
      section_width: 225
      rim_diameter: 17     # inches
