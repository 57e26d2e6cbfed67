# table class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 36); see manifest.yaml
name: table-fetch-0019
base_offset:
  position: [0.031273, 0.006549, -0.082408]
  orientation: [0.0, 0.0, -0.007066, 0.999975]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.874995, 0.03749, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.776127, 0.399267, 0.85], orientation: [0.0, 0.0, 0.655422, 0.755262]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.305146, -0.099474, 0.85], orientation: [0.0, 0.0, 0.512195, 0.858869]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.974397, -0.222253, 0.9], orientation: [0.0, 0.0, 0.513504, 0.858087]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.574828, 0.264524, 0.9], orientation: [0.0, 0.0, -0.419964, 0.907541]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.664737, -0.186385, 0.9], orientation: [0.0, 0.0, -0.382951, 0.923769]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.02636, 0.180455, 0.9], orientation: [0.0, 0.0, 0.510672, 0.859776]}
