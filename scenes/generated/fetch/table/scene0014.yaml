# table class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
name: table-fetch-0014
base_offset:
  position: [-0.099351, -0.003726, -0.063859]
  orientation: [0.0, 0.0, -0.245458, 0.969407]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.802347, 0.042889, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.753618, 0.431259, 0.85], orientation: [0.0, 0.0, -0.145522, 0.989355]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.270133, -0.097787, 0.85], orientation: [0.0, 0.0, 0.632064, 0.774916]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.985914, -0.166539, 0.9], orientation: [0.0, 0.0, -0.492416, 0.87036]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.721315, 0.115907, 0.9], orientation: [0.0, 0.0, -0.345284, 0.938498]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.582802, -0.107048, 0.9], orientation: [0.0, 0.0, -0.132922, 0.991127]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.101893, 0.113797, 0.9], orientation: [0.0, 0.0, 0.177337, 0.98415]}
