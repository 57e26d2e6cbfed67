# table class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 230); see manifest.yaml
name: table-baxter-0017
base_offset:
  position: [0.223045, 0.052886, -0.303888]
  orientation: [0.0, 0.0, -0.101706, 0.994814]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.84857, 0.032034, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.675668, 0.457775, 0.85], orientation: [0.0, 0.0, 0.660117, 0.751163]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.288147, 0.028723, 0.85], orientation: [0.0, 0.0, -0.211055, 0.977474]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.113508, -0.158139, 0.9], orientation: [0.0, 0.0, 0.000378, 1.0]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.572728, 0.223024, 0.9], orientation: [0.0, 0.0, -0.48233, 0.87599]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.636261, -0.255797, 0.9], orientation: [0.0, 0.0, -0.462045, 0.886856]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.088835, 0.115989, 0.9], orientation: [0.0, 0.0, 0.040937, 0.999162]}
