# narrow class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: baxter-narrow-0015
robot: ../../../../robots/baxter_left.yaml
scene: scene0015.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.064093
  left_s1: 0.690673
  left_e0: -0.593291
  left_e1: 0.860808
  left_w0: -2.182431
  left_w1: 1.234398
  left_w2: -2.834842
description: 'narrow: grasp Can2 (start: home; goal: IK of the grasp pose)'
