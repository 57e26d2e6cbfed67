# narrow class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: baxter-narrow-0012
robot: ../../../../robots/baxter_left.yaml
scene: scene0012.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.27362
  left_s1: 0.295004
  left_e0: -0.790373
  left_e1: 0.436306
  left_w0: -0.32267
  left_w1: -1.148078
  left_w2: 0.926191
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
