# A scene class for the Panda example: a table with a can and a wall behind it;
# grasp the can from above. Format: docs/class.md.
name: tabletop
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.0, 0.17]}
  - {name: table, box: {size: [0.6, 0.9, 0.04]}, position: [0.55, 0.0, 0.08]}
  - {name: wall, box: {size: [0.04, 0.9, 0.6]}, position: [0.87, 0.0, 0.4]}
  - {name: post, cylinder: {radius: 0.03, length: 0.5}, position: [0.45, 0.25, 0.35]}
variation:
  scene: {position: [0.05, 0.1, 0.0], rpy: [0, 0, 0.3]}
  objects:
    - {names: [Can1], position: [0.08, 0.15, 0]}
grasp:
  objects: [Can1]
  offset: {position: [0, 0, 0.22], orientation: [1, 0, 0, 0]}   # hand above the can, z pointing down
  position_tolerance: 0.01
  orientation_tolerance: 0.01
robots:
  panda:
    robot: panda.yaml
