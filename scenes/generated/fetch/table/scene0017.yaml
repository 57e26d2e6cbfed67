# table class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
name: table-fetch-0017
base_offset:
  position: [-0.012198, 0.015122, 0.001853]
  orientation: [0.0, 0.0, 0.608884, 0.793259]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.862815, 0.034982, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.651035, 0.426552, 0.85], orientation: [0.0, 0.0, 0.011954, 0.999929]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.27498, -0.017715, 0.85], orientation: [0.0, 0.0, 0.181123, 0.98346]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.033481, -0.248102, 0.9], orientation: [0.0, 0.0, -0.662502, 0.74906]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.668265, 0.169569, 0.9], orientation: [0.0, 0.0, -0.475567, 0.879679]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.688496, -0.132049, 0.9], orientation: [0.0, 0.0, 0.084758, 0.996402]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.111335, 0.23326, 0.9], orientation: [0.0, 0.0, 0.063767, 0.997965]}
