# table class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
name: table-fetch-0004
base_offset:
  position: [0.00398, -0.064609, -0.025469]
  orientation: [0.0, 0.0, 0.308758, 0.951141]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.856835, -0.044668, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.710636, 0.353445, 0.85], orientation: [0.0, 0.0, -0.662877, 0.748729]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.360713, -0.02909, 0.85], orientation: [0.0, 0.0, -0.023342, 0.999728]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.070233, -0.134087, 0.9], orientation: [0.0, 0.0, 0.379874, 0.925038]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.737931, 0.224435, 0.9], orientation: [0.0, 0.0, -0.040951, 0.999161]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.697803, -0.229987, 0.9], orientation: [0.0, 0.0, 0.700958, 0.713203]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.038024, 0.156201, 0.9], orientation: [0.0, 0.0, -0.354116, 0.935202]}
