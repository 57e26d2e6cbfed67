# table class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
name: table-baxter-0003
base_offset:
  position: [0.136497, -0.036866, -0.413066]
  orientation: [0.0, 0.0, 0.101219, 0.994864]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.88973, -0.006399, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.766785, 0.438813, 0.85], orientation: [0.0, 0.0, 0.503697, 0.86388]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.377587, -0.08054, 0.85], orientation: [0.0, 0.0, -0.541956, 0.840407]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.120042, -0.165156, 0.9], orientation: [0.0, 0.0, -0.65493, 0.75569]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.606437, 0.191658, 0.9], orientation: [0.0, 0.0, 0.230687, 0.973028]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.605927, -0.178309, 0.9], orientation: [0.0, 0.0, -0.054553, 0.998511]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.113521, 0.261405, 0.9], orientation: [0.0, 0.0, -0.656605, 0.754235]}
