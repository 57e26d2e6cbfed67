# table class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 10); see manifest.yaml
name: table-fetch-0003
base_offset:
  position: [-0.000284, -0.058933, 0.023437]
  orientation: [0.0, 0.0, -0.681728, 0.731605]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.819467, 0.049695, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.714389, 0.32409, 0.85], orientation: [0.0, 0.0, -0.204655, 0.978834]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.445436, -0.021389, 0.85], orientation: [0.0, 0.0, 0.12917, 0.991622]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.105518, -0.296568, 0.9], orientation: [0.0, 0.0, 0.501273, 0.865289]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.595678, 0.246901, 0.9], orientation: [0.0, 0.0, 0.282233, 0.959346]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.570077, -0.285943, 0.9], orientation: [0.0, 0.0, 0.53816, 0.842843]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.006404, 0.101898, 0.9], orientation: [0.0, 0.0, -0.234858, 0.97203]}
