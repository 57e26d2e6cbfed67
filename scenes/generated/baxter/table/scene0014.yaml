# table class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 198); see manifest.yaml
name: table-baxter-0014
base_offset:
  position: [0.10409, -0.06355, -0.48685]
  orientation: [0.0, 0.0, 0.003372, 0.999994]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.817236, 0.026132, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.774518, 0.342788, 0.85], orientation: [0.0, 0.0, -0.326528, 0.945188]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.302061, 0.089975, 0.85], orientation: [0.0, 0.0, -0.531622, 0.846982]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.964398, -0.244573, 0.9], orientation: [0.0, 0.0, -0.464576, 0.885533]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.592856, 0.12763, 0.9], orientation: [0.0, 0.0, 0.6645, 0.747288]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.605107, -0.152693, 0.9], orientation: [0.0, 0.0, -0.241937, 0.970292]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.026631, 0.157351, 0.9], orientation: [0.0, 0.0, -0.263522, 0.964653]}
