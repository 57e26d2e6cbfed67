# table class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 269); see manifest.yaml
name: table-baxter-0018
base_offset:
  position: [0.171436, 0.005677, -0.458786]
  orientation: [0.0, 0.0, 0.092052, 0.995754]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.839004, -0.038543, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.682988, 0.42584, 0.85], orientation: [0.0, 0.0, -0.399803, 0.916601]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.400794, -0.028577, 0.85], orientation: [0.0, 0.0, -0.032408, 0.999475]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.135536, -0.184759, 0.9], orientation: [0.0, 0.0, 0.682641, 0.730754]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.625194, 0.176405, 0.9], orientation: [0.0, 0.0, 0.209618, 0.977783]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.672901, -0.289928, 0.9], orientation: [0.0, 0.0, 0.66363, 0.748061]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.035563, 0.121199, 0.9], orientation: [0.0, 0.0, -0.03515, 0.999382]}
