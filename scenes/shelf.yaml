# MotionBenchMaker's "bookshelf_small" scene (reference/scenes.md), nominal but for the
# cans' y (randomised +-0.45 in the benchmark): at y = 0 all three stand in one
# line and Can1 cannot be reached from the front.
name: shelf
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0, 1.08]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.3, 1.08]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.3, 1.08]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1, 0, 1]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1, -0.5, 1.15]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1, 0.5, 1.15]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1, 0, 1.3]}
