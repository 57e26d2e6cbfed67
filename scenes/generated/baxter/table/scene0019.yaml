# table class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 284); see manifest.yaml
name: table-baxter-0019
base_offset:
  position: [0.230465, -0.011906, -0.323191]
  orientation: [0.0, 0.0, -0.04963, 0.998768]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.820562, 0.028879, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.708542, 0.403057, 0.85], orientation: [0.0, 0.0, -0.414035, 0.910261]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.43606, -0.094169, 0.85], orientation: [0.0, 0.0, 0.547811, 0.836602]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.122366, -0.160893, 0.9], orientation: [0.0, 0.0, 0.612663, 0.790344]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.713814, 0.254517, 0.9], orientation: [0.0, 0.0, -0.113908, 0.993491]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.602885, -0.266153, 0.9], orientation: [0.0, 0.0, 0.640021, 0.768357]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.069187, 0.140927, 0.9], orientation: [0.0, 0.0, 0.692423, 0.721492]}
