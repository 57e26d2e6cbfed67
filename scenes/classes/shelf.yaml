# Shelf: MotionBenchMaker's "bookshelf_small" (reference/scenes.md). One shelf
# board with three cans; front grasp of the deepest can. Format:
# hyperplan/problems/classes.py.
name: shelf
mbm_name: bookshelf_small
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0, 1.08]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0, 1.08]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0, 1.08]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1, 0, 1]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1, -0.5, 1.15]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1, 0.5, 1.15]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1, 0, 1.3]}
variation:
  scene: {position: [0.1, 0.1, 0.4], rpy: [0, 0, 1.57]}
  objects:
    - {names: [Can1, Can2, Can3], position: [0, 0.45, 0]}
grasp:
  objects: [Can1]
  offset: {position: [-0.2, 0, 0.05]}   # from the front
  position_tolerance: 0.01
  orientation_tolerance: 0.01
robots:
  fetch:
    robot: ../../robots/fetch.yaml
  baxter:
    robot: ../../robots/baxter_left.yaml
    base_offset: {position: [0.4, 0, -0.7]}
    ee_offset: {position: [0, 0, -0.25], orientation: [0, -0.707, 0, 0.707]}
    # Can1 stands 1.3 m ahead of Baxter's base here: its grasp pose (1.35 m) is
    # beyond the arm's ~1.25 m horizontal reach but for a few variations, and
    # none of those passed the checks in a trial (0 of 18 attempts). Baxter
    # takes the front can, as MBM's own published Baxter sets do (see tall.yaml).
    grasp_objects: [Can3]
