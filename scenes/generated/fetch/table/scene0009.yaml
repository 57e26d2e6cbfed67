# table class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
name: table-fetch-0009
base_offset:
  position: [0.055598, -0.070254, -0.071004]
  orientation: [0.0, 0.0, 0.527053, 0.849833]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.819807, 0.018119, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.664466, 0.351042, 0.85], orientation: [0.0, 0.0, -0.579222, 0.81517]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.343007, -0.019197, 0.85], orientation: [0.0, 0.0, -0.428756, 0.90342]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.084614, -0.236521, 0.9], orientation: [0.0, 0.0, -0.302528, 0.953141]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.684723, 0.136001, 0.9], orientation: [0.0, 0.0, 0.518954, 0.854802]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.610726, -0.158207, 0.9], orientation: [0.0, 0.0, 0.320682, 0.947187]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.09108, 0.284499, 0.9], orientation: [0.0, 0.0, 0.318562, 0.947902]}
