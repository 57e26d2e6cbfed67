# table class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 120); see manifest.yaml
name: table-baxter-0008
base_offset:
  position: [0.149563, 0.045517, -0.420117]
  orientation: [0.0, 0.0, -0.086146, 0.996282]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.831335, 0.023158, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.670823, 0.358698, 0.85], orientation: [0.0, 0.0, -0.615698, 0.787982]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.418394, -0.030692, 0.85], orientation: [0.0, 0.0, 0.568164, 0.822915]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.063671, -0.17161, 0.9], orientation: [0.0, 0.0, 0.470182, 0.88257]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.569804, 0.180563, 0.9], orientation: [0.0, 0.0, -0.670502, 0.741907]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.682225, -0.153604, 0.9], orientation: [0.0, 0.0, -0.470998, 0.882134]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.993712, 0.286727, 0.9], orientation: [0.0, 0.0, 0.405899, 0.913918]}
