# table class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
name: table-fetch-0005
base_offset:
  position: [-0.015268, 0.026121, -0.042124]
  orientation: [0.0, 0.0, 0.663041, 0.748583]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.891486, -0.042038, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.78158, 0.318671, 0.85], orientation: [0.0, 0.0, 0.48985, 0.871807]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.337545, 0.06222, 0.85], orientation: [0.0, 0.0, 0.479068, 0.877778]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.115123, -0.229635, 0.9], orientation: [0.0, 0.0, 0.548585, 0.836095]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.643778, 0.122339, 0.9], orientation: [0.0, 0.0, 0.255291, 0.966864]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.749115, -0.136921, 0.9], orientation: [0.0, 0.0, 0.540169, 0.841557]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.018487, 0.286289, 0.9], orientation: [0.0, 0.0, -0.397716, 0.917509]}
