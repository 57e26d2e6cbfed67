# table class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 98); see manifest.yaml
name: table-baxter-0012
base_offset:
  position: [0.103625, -0.099359, -0.466525]
  orientation: [0.0, 0.0, -0.021471, 0.999769]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.818046, 0.014303, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.684915, 0.310638, 0.85], orientation: [0.0, 0.0, -0.660624, 0.750717]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.448505, 0.006406, 0.85], orientation: [0.0, 0.0, 0.137526, 0.990498]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.964325, -0.210972, 0.9], orientation: [0.0, 0.0, 0.679634, 0.733551]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.653326, 0.193609, 0.9], orientation: [0.0, 0.0, 0.416878, 0.908963]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.741009, -0.140377, 0.9], orientation: [0.0, 0.0, -0.500996, 0.865449]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.978045, 0.296876, 0.9], orientation: [0.0, 0.0, 0.334381, 0.942438]}
