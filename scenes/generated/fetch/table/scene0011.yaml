# table class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
name: table-fetch-0011
base_offset:
  position: [-0.02047, -0.069477, -0.020947]
  orientation: [0.0, 0.0, 0.472638, 0.881257]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.819056, 0.025644, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.848605, 0.302165, 0.85], orientation: [0.0, 0.0, -0.172632, 0.984986]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.299592, -0.004773, 0.85], orientation: [0.0, 0.0, 0.060907, 0.998143]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.142202, -0.167269, 0.9], orientation: [0.0, 0.0, -0.504343, 0.863504]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.557843, 0.248811, 0.9], orientation: [0.0, 0.0, -0.002853, 0.999996]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.716751, -0.293881, 0.9], orientation: [0.0, 0.0, -0.284375, 0.958713]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.132527, 0.126582, 0.9], orientation: [0.0, 0.0, -0.020457, 0.999791]}
