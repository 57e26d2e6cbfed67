# table class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
name: table-fetch-0012
base_offset:
  position: [0.095629, 0.068082, 0.052626]
  orientation: [0.0, 0.0, 0.415542, 0.909574]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.898458, 0.040047, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.711123, 0.362553, 0.85], orientation: [0.0, 0.0, -0.337213, 0.941428]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.311273, 0.039183, 0.85], orientation: [0.0, 0.0, -0.049036, 0.998797]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.0375, -0.229607, 0.9], orientation: [0.0, 0.0, 0.699194, 0.714932]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.740884, 0.22496, 0.9], orientation: [0.0, 0.0, -0.327276, 0.944929]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.614799, -0.246225, 0.9], orientation: [0.0, 0.0, 0.182928, 0.983126]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.084111, 0.263494, 0.9], orientation: [0.0, 0.0, 0.328226, 0.944599]}
