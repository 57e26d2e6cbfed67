# table class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 18); see manifest.yaml
name: table-fetch-0007
base_offset:
  position: [0.080063, -0.060171, -0.011247]
  orientation: [0.0, 0.0, -0.12186, 0.992547]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.857283, -0.041708, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.675806, 0.346955, 0.85], orientation: [0.0, 0.0, 0.065349, 0.997862]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.336811, 0.042815, 0.85], orientation: [0.0, 0.0, -0.493794, 0.869579]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.958499, -0.278132, 0.9], orientation: [0.0, 0.0, -0.51643, 0.85633]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.684508, 0.202415, 0.9], orientation: [0.0, 0.0, -0.675215, 0.737621]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.601399, -0.259868, 0.9], orientation: [0.0, 0.0, -0.612907, 0.790155]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.146892, 0.194267, 0.9], orientation: [0.0, 0.0, -0.094023, 0.99557]}
