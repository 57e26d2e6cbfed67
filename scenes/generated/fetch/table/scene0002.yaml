# table class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
name: table-fetch-0002
base_offset:
  position: [0.051937, 0.05518, -0.069869]
  orientation: [0.0, 0.0, 0.054701, 0.998503]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.865513, 0.009998, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.700561, 0.319435, 0.85], orientation: [0.0, 0.0, -0.631365, 0.775486]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.419238, 0.065467, 0.85], orientation: [0.0, 0.0, 0.298713, 0.954343]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.038624, -0.261319, 0.9], orientation: [0.0, 0.0, 0.61223, 0.79068]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.613674, 0.193913, 0.9], orientation: [0.0, 0.0, 0.488931, 0.872323]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.596501, -0.217421, 0.9], orientation: [0.0, 0.0, -0.134717, 0.990884]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.0398, 0.212025, 0.9], orientation: [0.0, 0.0, 0.659925, 0.751332]}
