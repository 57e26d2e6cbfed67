# table class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
name: table-fetch-0001
base_offset:
  position: [0.076614, -0.054281, -0.017871]
  orientation: [0.0, 0.0, -0.426169, 0.904644]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.868944, 0.032654, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.828441, 0.300357, 0.85], orientation: [0.0, 0.0, -0.376723, 0.926326]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.252708, -0.012023, 0.85], orientation: [0.0, 0.0, 0.449445, 0.893308]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.138282, -0.205929, 0.9], orientation: [0.0, 0.0, 0.60555, 0.795807]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.587347, 0.248334, 0.9], orientation: [0.0, 0.0, 0.542816, 0.839851]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.651022, -0.218091, 0.9], orientation: [0.0, 0.0, -0.135472, 0.990781]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.973172, 0.280426, 0.9], orientation: [0.0, 0.0, -0.694123, 0.719856]}
