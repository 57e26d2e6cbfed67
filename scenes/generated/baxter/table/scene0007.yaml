# table class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 105); see manifest.yaml
name: table-baxter-0007
base_offset:
  position: [0.173567, -0.026664, -0.301266]
  orientation: [0.0, 0.0, -0.066031, 0.997818]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.824612, 0.026868, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.82623, 0.443463, 0.85], orientation: [0.0, 0.0, -0.63068, 0.776043]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.407594, -0.068985, 0.85], orientation: [0.0, 0.0, -0.459455, 0.888201]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.970778, -0.154226, 0.9], orientation: [0.0, 0.0, 0.102444, 0.994739]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.663494, 0.255812, 0.9], orientation: [0.0, 0.0, -0.39414, 0.919051]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.667482, -0.221792, 0.9], orientation: [0.0, 0.0, 0.310323, 0.950631]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.094615, 0.259568, 0.9], orientation: [0.0, 0.0, -0.278048, 0.960567]}
