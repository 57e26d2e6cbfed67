# table class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
name: table-baxter-0003
base_offset:
  position: [0.157392, -0.035618, -0.330469]
  orientation: [0.0, 0.0, 0.108318, 0.994116]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.88036, -0.025784, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.688012, 0.490375, 0.85], orientation: [0.0, 0.0, -0.530816, 0.847487]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.322476, -0.086215, 0.85], orientation: [0.0, 0.0, 0.555964, 0.831206]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.014079, -0.251951, 0.9], orientation: [0.0, 0.0, -0.458333, 0.888781]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.654214, 0.140524, 0.9], orientation: [0.0, 0.0, -0.109308, 0.994008]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.687452, -0.244284, 0.9], orientation: [0.0, 0.0, -0.389063, 0.921211]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.964115, 0.277932, 0.9], orientation: [0.0, 0.0, -0.441123, 0.897447]}
