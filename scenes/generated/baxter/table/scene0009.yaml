# table class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 127); see manifest.yaml
name: table-baxter-0009
base_offset:
  position: [0.240593, 0.060467, -0.424268]
  orientation: [0.0, 0.0, 0.054414, 0.998518]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.859906, 0.036491, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.652314, 0.497154, 0.85], orientation: [0.0, 0.0, -0.283522, 0.958966]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.416054, -0.073212, 0.85], orientation: [0.0, 0.0, 0.544963, 0.83846]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.007478, -0.26897, 0.9], orientation: [0.0, 0.0, 0.66236, 0.749186]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.579209, 0.19835, 0.9], orientation: [0.0, 0.0, -0.428494, 0.903545]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.652225, -0.232429, 0.9], orientation: [0.0, 0.0, -0.102438, 0.994739]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.953191, 0.265416, 0.9], orientation: [0.0, 0.0, 0.639589, 0.768717]}
