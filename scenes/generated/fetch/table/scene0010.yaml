# table class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 22); see manifest.yaml
name: table-fetch-0010
base_offset:
  position: [-0.022977, -0.080171, -0.041357]
  orientation: [0.0, 0.0, -0.583361, 0.812213]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.864486, -0.015097, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.660171, 0.422115, 0.85], orientation: [0.0, 0.0, 0.583752, 0.811932]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.29601, 0.015506, 0.85], orientation: [0.0, 0.0, -0.346513, 0.938045]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.019668, -0.217568, 0.9], orientation: [0.0, 0.0, 0.329339, 0.944212]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.605285, 0.26095, 0.9], orientation: [0.0, 0.0, -0.010223, 0.999948]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.566115, -0.29655, 0.9], orientation: [0.0, 0.0, 0.467104, 0.884203]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.984354, 0.232424, 0.9], orientation: [0.0, 0.0, 0.63766, 0.770318]}
