# table class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
name: table-baxter-0008
base_offset:
  position: [0.201945, 0.10214, -0.351709]
  orientation: [0.0, 0.0, 0.11354, 0.993533]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.832039, -0.011928, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.671807, 0.322961, 0.85], orientation: [0.0, 0.0, 0.492219, 0.870471]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.34457, 0.062567, 0.85], orientation: [0.0, 0.0, -0.52524, 0.850954]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.055262, -0.245507, 0.9], orientation: [0.0, 0.0, -0.705333, 0.708876]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.701401, 0.27862, 0.9], orientation: [0.0, 0.0, 0.05745, 0.998348]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.665001, -0.128954, 0.9], orientation: [0.0, 0.0, 0.168065, 0.985776]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.022377, 0.181572, 0.9], orientation: [0.0, 0.0, 0.052188, 0.998637]}
