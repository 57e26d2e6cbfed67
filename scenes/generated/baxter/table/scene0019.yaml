# table class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 262); see manifest.yaml
name: table-baxter-0019
base_offset:
  position: [0.152161, 0.037574, -0.478464]
  orientation: [0.0, 0.0, -0.031808, 0.999494]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.807201, -0.035626, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.804972, 0.467127, 0.85], orientation: [0.0, 0.0, -0.003533, 0.999994]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.35909, -0.060847, 0.85], orientation: [0.0, 0.0, -0.117, 0.993132]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.038586, -0.133817, 0.9], orientation: [0.0, 0.0, 0.704276, 0.709927]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.558531, 0.193267, 0.9], orientation: [0.0, 0.0, -0.68895, 0.724808]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.550714, -0.263583, 0.9], orientation: [0.0, 0.0, -0.397032, 0.917805]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.959319, 0.280388, 0.9], orientation: [0.0, 0.0, -0.523864, 0.851802]}
