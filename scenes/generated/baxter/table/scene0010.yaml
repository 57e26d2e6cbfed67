# table class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 130); see manifest.yaml
name: table-baxter-0010
base_offset:
  position: [0.206225, 0.008982, -0.466345]
  orientation: [0.0, 0.0, 0.031642, 0.999499]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.804782, 0.008563, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.670868, 0.358022, 0.85], orientation: [0.0, 0.0, 0.670499, 0.74191]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.314394, 0.095232, 0.85], orientation: [0.0, 0.0, 0.567136, 0.823624]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.090907, -0.256355, 0.9], orientation: [0.0, 0.0, 0.357114, 0.934061]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.683066, 0.230357, 0.9], orientation: [0.0, 0.0, -0.500423, 0.865781]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.634474, -0.190208, 0.9], orientation: [0.0, 0.0, -0.352086, 0.935968]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.019308, 0.235368, 0.9], orientation: [0.0, 0.0, -0.165423, 0.986223]}
