# Tall pick: MotionBenchMaker's "bookshelf_tall" (reference/scenes.md). A tall
# bookshelf, three boards of three cans; front grasp of a can in the deepest
# column. Format: hyperplan/problems/classes.py.
name: tall
mbm_name: bookshelf_tall
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0, 1.38]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0, 1.38]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0, 1.38]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0, 0.78]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0, 0.78]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0, 0.78]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0, 1.08]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0, 1.08]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0, 1.08]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1, 0, 0.7]}
  - {name: shelf_middle_bottom, box: [1.2, 1, 0.04], position: [1, 0, 1.0]}
  - {name: shelf_middle_top, box: [1.2, 1, 0.04], position: [1, 0, 1.3]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1, 0, 1.6]}
  - {name: side_left, box: [1.3, 0.04, 1.64], position: [1, -0.5, 0.82]}
  - {name: side_right, box: [1.3, 0.04, 1.64], position: [1, 0.5, 0.82]}
variation:
  scene: {position: [0.1, 0.1, 0], rpy: [0, 0, 1.57]}
  objects:
    - {names: [Can1, Can2, Can3, Can4, Can5, Can6, Can7, Can8, Can9], position: [0, 0.45, 0]}
grasp:
  objects: [Can1, Can4, Can7]
  offset: {position: [-0.2, 0, 0.05]}   # from the front
  position_tolerance: 0.01
  orientation_tolerance: 0.01
robots:
  fetch:
    robot: ../../robots/fetch.yaml
  baxter:
    robot: ../../robots/baxter_left.yaml
    base_offset: {position: [0.5, 0, -1]}
    ee_offset: {position: [0, 0, -0.25], orientation: [0, -0.707, 0, 0.707]}
    # The deep column is 1.4 m ahead of Baxter here (grasp pose 1.45 m, out of
    # reach). MBM's published Baxter sets (bookshelf_tall_both_arms easy, medium,
    # hard: 1,800 goals) all grasp the front column Can3/6/9 (easy_queries_tall).
    grasp_objects: [Can3, Can6, Can9]
