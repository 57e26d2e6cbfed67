# table class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 83); see manifest.yaml
name: table-baxter-0004
base_offset:
  position: [0.146051, -0.087513, -0.400984]
  orientation: [0.0, 0.0, -0.111625, 0.99375]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.809314, -0.009932, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.781326, 0.3577, 0.85], orientation: [0.0, 0.0, -0.340992, 0.940066]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.336122, 0.006865, 0.85], orientation: [0.0, 0.0, 0.519173, 0.854669]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.084568, -0.287946, 0.9], orientation: [0.0, 0.0, 0.48835, 0.872648]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.575522, 0.263143, 0.9], orientation: [0.0, 0.0, -0.682787, 0.730617]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.661335, -0.264611, 0.9], orientation: [0.0, 0.0, 0.362787, 0.931872]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.969838, 0.20457, 0.9], orientation: [0.0, 0.0, -0.117501, 0.993073]}
