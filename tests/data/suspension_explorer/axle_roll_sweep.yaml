# A hand-written suspension-explorer axle sweep: opposite wheel travels out to ±40 mm and back,
# the rack held at the centre.
version: 1
targets:
  - type: point
    point: wheel_center
    side: left
    direction: {axis: z}
    mode: relative
    values: [0, 10, 20, 30, 40, 30, 20, 10, 0, -10, -20, -30, -40, -30, -20, -10, 0]
  - type: point
    point: wheel_center
    side: right
    direction: {axis: z}
    values: [0, -10, -20, -30, -40, -30, -20, -10, 0, 10, 20, 30, 40, 30, 20, 10, 0]
  - type: actuator_position
    actuator: rack
    direction: {axis: y}
    hold: true
