# table class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 265); see manifest.yaml
name: table-baxter-0020
base_offset:
  position: [-0.08629, 0.234367, -0.439753]
  orientation: [0.0, 0.0, 0.679371, 0.733795]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.893392, -0.01304, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.706684, 0.419285, 0.85], orientation: [0.0, 0.0, 0.195924, 0.980619]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.384272, -0.077197, 0.85], orientation: [0.0, 0.0, -0.281564, 0.959542]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.057903, -0.209077, 0.9], orientation: [0.0, 0.0, -0.4156, 0.909548]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.676521, 0.296899, 0.9], orientation: [0.0, 0.0, -0.094169, 0.995556]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.65407, -0.284512, 0.9], orientation: [0.0, 0.0, -0.676201, 0.736717]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.026863, 0.227182, 0.9], orientation: [0.0, 0.0, -0.412023, 0.911173]}
