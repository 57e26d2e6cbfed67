# table class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
name: table-fetch-0006
base_offset:
  position: [0.015459, -0.077462, -0.014871]
  orientation: [0.0, 0.0, -0.155105, 0.987898]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.871134, 0.014768, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.725962, 0.454878, 0.85], orientation: [0.0, 0.0, -0.431084, 0.902312]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.349439, 0.017163, 0.85], orientation: [0.0, 0.0, 0.132155, 0.991229]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.954509, -0.14953, 0.9], orientation: [0.0, 0.0, 0.504078, 0.863658]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.674212, 0.254503, 0.9], orientation: [0.0, 0.0, -0.58102, 0.813889]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.689425, -0.146624, 0.9], orientation: [0.0, 0.0, 0.067205, 0.997739]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.069038, 0.19906, 0.9], orientation: [0.0, 0.0, 0.457441, 0.88924]}
