# Table: MotionBenchMaker's "table_pick" (reference/scenes.md). A table with a can
# among clutter; front grasp of the can. Format: hyperplan/problems/classes.py.
name: table
mbm_name: table_pick
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0, 0.7]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.85, 0, 0.8]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.75, 0.4, 0.85]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.35, 0, 0.85]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.05, -0.2, 0.9]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.65, 0.2, 0.9]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.65, -0.2, 0.9]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.05, 0.2, 0.9]}
variation:
  scene: {position: [0.1, 0.1, 0.1], rpy: [0, 0, 1.57]}
  objects:
    - {names: [Can1], position: [0.05, 0.05, 0]}
    - {names: [Object1, Object2, Object3, Object4, Object5, Cube], position: [0.1, 0.1, 0], rpy: [0, 0, 1.57]}
grasp:
  objects: [Can1]
  offset: {position: [-0.2, 0, 0.025]}   # from the front
  # MBM's queries_pick_table asks for these (tighter than its other classes)
  position_tolerance: 0.0001
  orientation_tolerance: 0.003
robots:
  fetch:
    robot: ../../robots/fetch.yaml
  baxter:
    robot: ../../robots/baxter_left.yaml
    base_offset: {position: [0.15, 0, -0.4]}
    ee_offset: {position: [0, 0, -0.25], orientation: [0, -0.707, 0, 0.707]}
