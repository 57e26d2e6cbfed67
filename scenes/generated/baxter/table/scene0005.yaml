# table class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
name: table-baxter-0005
base_offset:
  position: [0.076141, 2.9e-05, -0.376534]
  orientation: [0.0, 0.0, -0.050467, 0.998726]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.843734, 0.036138, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.793693, 0.354212, 0.85], orientation: [0.0, 0.0, -0.210395, 0.977616]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.328722, 0.056795, 0.85], orientation: [0.0, 0.0, 0.702475, 0.711709]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.027572, -0.252983, 0.9], orientation: [0.0, 0.0, -0.085062, 0.996376]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.556378, 0.172613, 0.9], orientation: [0.0, 0.0, 0.401729, 0.915759]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.559252, -0.151288, 0.9], orientation: [0.0, 0.0, 0.08076, 0.996734]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.097386, 0.159054, 0.9], orientation: [0.0, 0.0, 0.610777, 0.791803]}
