# table class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 214); see manifest.yaml
name: table-baxter-0015
base_offset:
  position: [0.245548, -0.055367, -0.332054]
  orientation: [0.0, 0.0, 0.033153, 0.99945]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.895267, 0.038002, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.819666, 0.449025, 0.85], orientation: [0.0, 0.0, 0.431727, 0.902004]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.391759, 0.092809, 0.85], orientation: [0.0, 0.0, 0.544785, 0.838576]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.968096, -0.250493, 0.9], orientation: [0.0, 0.0, -0.187012, 0.982358]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.731314, 0.294584, 0.9], orientation: [0.0, 0.0, -0.101608, 0.994825]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.579956, -0.298966, 0.9], orientation: [0.0, 0.0, -0.251537, 0.967848]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.048408, 0.201739, 0.9], orientation: [0.0, 0.0, -0.6318, 0.775131]}
