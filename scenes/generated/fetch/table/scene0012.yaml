# table class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
name: table-fetch-0012
base_offset:
  position: [-0.018428, 0.089021, -0.071777]
  orientation: [0.0, 0.0, 0.240289, 0.970701]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.820608, -0.023228, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.688916, 0.351132, 0.85], orientation: [0.0, 0.0, -0.568571, 0.822634]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.376506, -0.029653, 0.85], orientation: [0.0, 0.0, -0.439907, 0.898043]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.088409, -0.244134, 0.9], orientation: [0.0, 0.0, -0.219537, 0.975604]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.720981, 0.260672, 0.9], orientation: [0.0, 0.0, -0.019359, 0.999813]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.652993, -0.199045, 0.9], orientation: [0.0, 0.0, -0.463631, 0.886029]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.09749, 0.170261, 0.9], orientation: [0.0, 0.0, 0.511318, 0.859392]}
