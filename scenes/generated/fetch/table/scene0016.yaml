# table class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
name: table-fetch-0016
base_offset:
  position: [-0.07269, 0.090274, 0.094757]
  orientation: [0.0, 0.0, 0.049299, 0.998784]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.80048, -0.048544, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.755399, 0.300819, 0.85], orientation: [0.0, 0.0, 0.277342, 0.960771]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.346975, -0.024865, 0.85], orientation: [0.0, 0.0, 0.590278, 0.8072]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.145345, -0.218641, 0.9], orientation: [0.0, 0.0, -0.691204, 0.72266]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.744654, 0.284268, 0.9], orientation: [0.0, 0.0, 0.64289, 0.765958]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.680749, -0.194082, 0.9], orientation: [0.0, 0.0, 0.042543, 0.999095]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.964597, 0.239799, 0.9], orientation: [0.0, 0.0, -0.562469, 0.826819]}
