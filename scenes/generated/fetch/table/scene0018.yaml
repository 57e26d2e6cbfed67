# table class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
name: table-fetch-0018
base_offset:
  position: [0.030342, -0.026428, -0.035518]
  orientation: [0.0, 0.0, 0.587505, 0.809221]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.836644, 0.038443, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.708127, 0.46214, 0.85], orientation: [0.0, 0.0, -0.327401, 0.944885]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.408026, -0.016368, 0.85], orientation: [0.0, 0.0, 0.583442, 0.812155]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.082228, -0.275685, 0.9], orientation: [0.0, 0.0, -0.145581, 0.989346]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.621076, 0.201141, 0.9], orientation: [0.0, 0.0, 0.669795, 0.742546]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.685417, -0.298541, 0.9], orientation: [0.0, 0.0, -0.463067, 0.886323]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.999352, 0.292268, 0.9], orientation: [0.0, 0.0, -0.48019, 0.877165]}
