# table class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 328); see manifest.yaml
name: table-baxter-0020
base_offset:
  position: [0.194965, -0.072116, -0.341162]
  orientation: [0.0, 0.0, 0.011684, 0.999932]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.827831, 0.039663, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.733059, 0.37925, 0.85], orientation: [0.0, 0.0, 0.143252, 0.989686]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.328561, -0.02485, 0.85], orientation: [0.0, 0.0, -0.427563, 0.903986]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.042034, -0.128089, 0.9], orientation: [0.0, 0.0, -0.590775, 0.806836]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.642422, 0.278524, 0.9], orientation: [0.0, 0.0, -0.598488, 0.801132]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.660159, -0.145719, 0.9], orientation: [0.0, 0.0, -0.414299, 0.910141]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.993917, 0.125943, 0.9], orientation: [0.0, 0.0, 0.260752, 0.965406]}
