# narrow class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 96); see manifest.yaml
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
  left_s0: 0.472128
  left_s1: -0.599126
  left_e0: 0.934681
  left_e1: 2.362879
  left_w0: -2.70072
  left_w1: 1.883395
  left_w2: 2.471857
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
