# Narrow pick: MotionBenchMaker's "bookshelf_thin" (reference/scenes.md). A
# narrow bookshelf split by a vertical board, five boards of two cans; front
# grasp of a can in the deep row. Format: hyperplan/problems/classes.py.
name: narrow
mbm_name: bookshelf_thin
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.25, 0.44]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.25, 0.44]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.25, 0.69]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.25, 0.69]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.25, 0.94]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.25, 0.94]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.25, 1.19]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.25, 1.19]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.25, 1.44]}
  - {name: Can10, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.25, 1.44]}
  - {name: shelf_bottom, box: [0.62, 1, 0.04], position: [1, 0, 0.35]}
  - {name: shelf_middle_bottom, box: [0.62, 1, 0.04], position: [1, 0, 0.6]}
  - {name: shelf_middle, box: [0.62, 1, 0.04], position: [1, 0, 0.85]}
  - {name: shelf_middle_top, box: [0.62, 1, 0.04], position: [1, 0, 1.1]}
  - {name: shelf_top, box: [0.62, 1, 0.04], position: [1, 0, 1.35]}
  - {name: shelf_top_top, box: [0.62, 1, 0.04], position: [1, 0, 1.6]}
  - {name: shelf_vert, box: [0.62, 0.04, 1.4], position: [1, 0, 0.9]}
  - {name: leg_fr, box: [0.04, 0.04, 1.64], position: [0.7, 0.5, 0.82]}
  - {name: leg_fl, box: [0.04, 0.04, 1.64], position: [0.7, -0.5, 0.82]}
  - {name: leg_br, box: [0.04, 0.04, 1.64], position: [1.3, 0.5, 0.82]}
  - {name: leg_bl, box: [0.04, 0.04, 1.64], position: [1.3, -0.5, 0.82]}
variation:
  scene: {position: [0.1, 0.1, 0], rpy: [0, 0, 1.57]}
  objects:
    - {names: [Can1, Can2, Can3, Can4, Can5, Can6, Can7, Can8, Can9, Can10], position: [0, 0.2, 0]}
grasp:
  objects: [Can1, Can3, Can5, Can7, Can9]
  offset: {position: [-0.2, 0, 0.05]}   # from the front
  position_tolerance: 0.01
  orientation_tolerance: 0.01
robots:
  fetch:
    robot: ../../robots/fetch.yaml
  baxter:
    robot: ../../robots/baxter_left.yaml
    base_offset: {position: [0.1, 0, -0.7]}
    ee_offset: {position: [0, 0, -0.25], orientation: [0, -0.707, 0, 0.707]}
    # The deep row (x = 1.1, grasp pose 1.25 m ahead) is at the edge of Baxter's
    # reach (Can1 never reachable, the others in 20-50 % of variations before
    # collisions); Baxter takes the front row, as for shelf and tall.
    grasp_objects: [Can2, Can4, Can6, Can8, Can10]
