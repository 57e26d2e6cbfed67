# table class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
name: table-fetch-0013
base_offset:
  position: [0.0985, 0.097347, -0.069347]
  orientation: [0.0, 0.0, -0.268327, 0.963328]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.883554, -0.024227, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.839681, 0.394047, 0.85], orientation: [0.0, 0.0, 0.003481, 0.999994]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.411582, -0.02449, 0.85], orientation: [0.0, 0.0, 0.523462, 0.852049]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.982482, -0.113185, 0.9], orientation: [0.0, 0.0, 0.335571, 0.942015]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.73396, 0.125657, 0.9], orientation: [0.0, 0.0, 0.096784, 0.995305]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.724966, -0.269183, 0.9], orientation: [0.0, 0.0, 0.283112, 0.959087]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.1368, 0.276481, 0.9], orientation: [0.0, 0.0, -0.559121, 0.829086]}
