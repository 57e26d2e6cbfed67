# table class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 180); see manifest.yaml
name: table-baxter-0012
base_offset:
  position: [0.087666, -0.071655, -0.463491]
  orientation: [0.0, 0.0, 0.035717, 0.999362]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.847458, 0.020416, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.812413, 0.345138, 0.85], orientation: [0.0, 0.0, 0.240447, 0.970662]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.330866, 0.080847, 0.85], orientation: [0.0, 0.0, -0.169653, 0.985504]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.047349, -0.123747, 0.9], orientation: [0.0, 0.0, 0.154768, 0.987951]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.669095, 0.26398, 0.9], orientation: [0.0, 0.0, 0.605942, 0.795509]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.660403, -0.158969, 0.9], orientation: [0.0, 0.0, -0.462006, 0.886877]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.00203, 0.190913, 0.9], orientation: [0.0, 0.0, 0.55211, 0.833771]}
