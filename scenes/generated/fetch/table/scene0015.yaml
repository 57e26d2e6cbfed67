# table class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
name: table-fetch-0015
base_offset:
  position: [-0.073573, 0.055862, -0.030944]
  orientation: [0.0, 0.0, -0.17618, 0.984358]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.843115, 0.026271, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.77617, 0.410148, 0.85], orientation: [0.0, 0.0, 0.115728, 0.993281]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.362608, 0.084972, 0.85], orientation: [0.0, 0.0, 0.197358, 0.980332]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.121046, -0.143691, 0.9], orientation: [0.0, 0.0, 0.631416, 0.775444]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.570468, 0.25157, 0.9], orientation: [0.0, 0.0, 0.593909, 0.804532]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.587699, -0.195028, 0.9], orientation: [0.0, 0.0, -0.088739, 0.996055]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.972888, 0.226437, 0.9], orientation: [0.0, 0.0, -0.471248, 0.882001]}
