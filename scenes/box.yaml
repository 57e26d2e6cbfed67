# MotionBenchMaker's "box" scene at its nominal pose (reference/scenes.md):
# an open box with a slanted cap, a can inside. Robot base frame.
name: box
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0, 0.55]}
  - {name: base, box: [0.7, 0.7, 0.04], position: [0.8, 0, 0.44]}
  - {name: side_left, box: [0.7, 0.04, 0.7], position: [0.8, -0.35, 0.8]}
  - {name: side_right, box: [0.7, 0.04, 0.7], position: [0.8, 0.35, 0.8]}
  - {name: side_front, box: [0.04, 0.7, 0.6], position: [0.45, 0, 0.7]}
  - {name: side_back, box: [0.04, 0.7, 0.7], position: [1.15, 0, 0.8]}
  - {name: side_cap, box: [0.7, 0.7, 0.04], position: [0.9, 0, 1.35], orientation: [0, 0.383, 0, 0.924]}
