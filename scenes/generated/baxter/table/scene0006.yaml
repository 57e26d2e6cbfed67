# table class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 101); see manifest.yaml
name: table-baxter-0006
base_offset:
  position: [0.131445, -0.124681, -0.438888]
  orientation: [0.0, 0.0, -0.14579, 0.989316]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.882633, -0.006933, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.825482, 0.424139, 0.85], orientation: [0.0, 0.0, 0.4084, 0.912803]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.412371, -0.052462, 0.85], orientation: [0.0, 0.0, 0.699479, 0.714653]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.130668, -0.237183, 0.9], orientation: [0.0, 0.0, -0.009831, 0.999952]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.612326, 0.188829, 0.9], orientation: [0.0, 0.0, 0.43618, 0.899859]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.590779, -0.225341, 0.9], orientation: [0.0, 0.0, 0.279238, 0.960222]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.116261, 0.128506, 0.9], orientation: [0.0, 0.0, 0.150089, 0.988672]}
