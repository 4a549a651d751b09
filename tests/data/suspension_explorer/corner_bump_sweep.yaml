# A hand-written suspension-explorer sweep: the wheel centre from 40 mm rebound to 60 mm bump.
version: 1
steps: 51
targets:
  - type: point
    point: wheel_center
    direction: {axis: z}
    mode: relative
    start: -40
    stop: 60
