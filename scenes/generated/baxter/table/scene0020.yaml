# table class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 141); see manifest.yaml
name: table-baxter-0020
base_offset:
  position: [0.08604, 0.243047, -0.337484]
  orientation: [0.0, 0.0, 0.642506, 0.76628]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.891939, -0.02706, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.672515, 0.47831, 0.85], orientation: [0.0, 0.0, -0.208105, 0.978107]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.344502, 0.032505, 0.85], orientation: [0.0, 0.0, -0.514474, 0.857506]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.979653, -0.224021, 0.9], orientation: [0.0, 0.0, 0.189496, 0.981881]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.697499, 0.282041, 0.9], orientation: [0.0, 0.0, -0.590513, 0.807028]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.716472, -0.176398, 0.9], orientation: [0.0, 0.0, 0.184331, 0.982864]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.999835, 0.272719, 0.9], orientation: [0.0, 0.0, -0.497577, 0.86742]}
