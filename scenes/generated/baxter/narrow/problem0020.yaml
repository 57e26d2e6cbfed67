# narrow class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 69); see manifest.yaml
id: baxter-narrow-0020
robot: ../../../../robots/baxter_left.yaml
scene: scene0020.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.18931
  left_s1: -1.435332
  left_e0: 1.379039
  left_e1: 1.460435
  left_w0: -1.648798
  left_w1: 0.986829
  left_w2: 1.470486
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
