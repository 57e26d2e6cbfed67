# table class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 92); see manifest.yaml
name: table-baxter-0005
base_offset:
  position: [0.167076, 0.027234, -0.374317]
  orientation: [0.0, 0.0, 0.02248, 0.999747]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.897261, 0.018148, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.67561, 0.344816, 0.85], orientation: [0.0, 0.0, 0.194985, 0.980806]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.301083, -0.043019, 0.85], orientation: [0.0, 0.0, -0.312157, 0.950031]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.101812, -0.237721, 0.9], orientation: [0.0, 0.0, -0.521499, 0.853252]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.661597, 0.244218, 0.9], orientation: [0.0, 0.0, -0.628958, 0.777439]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.580162, -0.186171, 0.9], orientation: [0.0, 0.0, 0.55153, 0.834155]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.061629, 0.207692, 0.9], orientation: [0.0, 0.0, 0.390584, 0.920567]}
