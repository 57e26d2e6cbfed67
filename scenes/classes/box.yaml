# Box: MotionBenchMaker's "box" (reference/scenes.md). An open box with a slanted
# cap; pick the can inside it from above. Format: hyperplan/problems/classes.py.
name: box
mbm_name: box
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0, 0.55]}
  - {name: base, box: [0.7, 0.7, 0.04], position: [0.8, 0, 0.44]}
  - {name: side_left, box: [0.7, 0.04, 0.7], position: [0.8, -0.35, 0.8]}
  - {name: side_right, box: [0.7, 0.04, 0.7], position: [0.8, 0.35, 0.8]}
  - {name: side_front, box: [0.04, 0.7, 0.6], position: [0.45, 0, 0.7]}
  - {name: side_back, box: [0.04, 0.7, 0.7], position: [1.15, 0, 0.8]}
  - {name: side_cap, box: [0.7, 0.7, 0.04], position: [0.9, 0, 1.35], orientation: [0, 0.383, 0, 0.924]}
variation:
  scene: {position: [0.1, 0.1, 0.1], rpy: [0, 0, 1.57]}
  objects:
    - {names: [Can1], position: [0, 0.2, 0]}
grasp:
  objects: [Can1]
  offset: {position: [0, 0, 0.25], orientation: [0, 0.707, 0, 0.707]}   # top-down
  position_tolerance: 0.01
  orientation_tolerance: 0.01
robots:
  fetch:
    robot: ../../robots/fetch.yaml
  baxter:
    robot: ../../robots/baxter_right.yaml
    base_offset: {position: [0.3, -0.2, -0.95], orientation: [0, 0, 0.707, -0.707]}
    # MBM's box_baxter config: the rotation is part of the offset (reference/scenes.md
    # gives only the position); without it the top-down grasp points sideways.
    ee_offset: {position: [0, 0, -0.15], orientation: [0, -0.707, 0, 0.707]}
