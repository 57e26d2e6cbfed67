# narrow class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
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
  left_s0: -1.617892
  left_s1: 0.346958
  left_e0: -0.788482
  left_e1: 0.291267
  left_w0: 2.802307
  left_w1: 1.06665
  left_w2: -2.201131
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
