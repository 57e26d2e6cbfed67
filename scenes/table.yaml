# MotionBenchMaker's "table_pick" scene at its nominal pose (reference/scenes.md).
name: table
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0, 0.7]}
  - {name: leg1, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35]}
  - {name: leg2, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35]}
  - {name: leg3, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35]}
  - {name: leg4, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.85, 0, 0.8]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.75, 0.4, 0.85]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.35, 0, 0.85]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.05, -0.2, 0.9]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.65, 0.2, 0.9]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.65, -0.2, 0.9]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.05, 0.2, 0.9]}
