# table class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 196); see manifest.yaml
name: table-baxter-0013
base_offset:
  position: [0.189056, -0.063816, -0.476813]
  orientation: [0.0, 0.0, -0.184995, 0.982739]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.875334, 0.016426, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.692839, 0.345278, 0.85], orientation: [0.0, 0.0, -0.58278, 0.81263]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.307286, 0.059401, 0.85], orientation: [0.0, 0.0, -0.666603, 0.745413]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.108977, -0.196701, 0.9], orientation: [0.0, 0.0, -0.604875, 0.796321]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.597235, 0.237459, 0.9], orientation: [0.0, 0.0, 0.283364, 0.959013]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.681988, -0.162026, 0.9], orientation: [0.0, 0.0, -0.591231, 0.806502]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.990729, 0.255985, 0.9], orientation: [0.0, 0.0, -0.606015, 0.795453]}
