# table class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 215); see manifest.yaml
name: table-baxter-0016
base_offset:
  position: [0.188752, 0.046223, -0.47039]
  orientation: [0.0, 0.0, 0.042355, 0.999103]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.899528, -0.035943, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.659305, 0.301455, 0.85], orientation: [0.0, 0.0, -0.167078, 0.985944]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.311562, 0.04376, 0.85], orientation: [0.0, 0.0, 0.371753, 0.928332]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.117714, -0.295899, 0.9], orientation: [0.0, 0.0, -0.315813, 0.948821]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.59319, 0.287382, 0.9], orientation: [0.0, 0.0, 0.180516, 0.983572]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.645392, -0.22568, 0.9], orientation: [0.0, 0.0, -0.598459, 0.801153]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.050009, 0.151905, 0.9], orientation: [0.0, 0.0, -0.41901, 0.907982]}
