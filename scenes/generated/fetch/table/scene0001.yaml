# table class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
name: table-fetch-0001
base_offset:
  position: [0.027392, -0.046043, -0.091805]
  orientation: [0.0, 0.0, 0.603614, 0.797277]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.860664, 0.02295, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.76886, 0.367582, 0.85], orientation: [0.0, 0.0, 0.1922, 0.981356]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.421481, -0.093283, 0.85], orientation: [0.0, 0.0, 0.065048, 0.997882]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.009942, -0.215463, 0.9], orientation: [0.0, 0.0, 0.229036, 0.973418]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.673077, 0.176736, 0.9], orientation: [0.0, 0.0, 0.23403, 0.972229]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.687689, -0.222216, 0.9], orientation: [0.0, 0.0, -0.293533, 0.955949]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.047167, 0.277898, 0.9], orientation: [0.0, 0.0, -0.276034, 0.961148]}
