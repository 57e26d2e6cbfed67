# table class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 71); see manifest.yaml
name: table-baxter-0009
base_offset:
  position: [0.188135, 0.097433, -0.457799]
  orientation: [0.0, 0.0, 0.188271, 0.982117]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.831772, 0.047147, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.792079, 0.486139, 0.85], orientation: [0.0, 0.0, 0.573974, 0.818873]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.301323, -0.037713, 0.85], orientation: [0.0, 0.0, 0.24229, 0.970204]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.130293, -0.106865, 0.9], orientation: [0.0, 0.0, 0.400337, 0.916368]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.719386, 0.209796, 0.9], orientation: [0.0, 0.0, -0.687496, 0.726188]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.620764, -0.105107, 0.9], orientation: [0.0, 0.0, -0.015127, 0.999886]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.056483, 0.250635, 0.9], orientation: [0.0, 0.0, -0.309394, 0.950934]}
