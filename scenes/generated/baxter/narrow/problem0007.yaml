# narrow class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-narrow-0007
robot: ../../../../robots/baxter_left.yaml
scene: scene0007.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.374945
  left_s1: 0.964266
  left_e0: 1.861994
  left_e1: 1.985782
  left_w0: 2.46065
  left_w1: 1.196048
  left_w2: 1.027574
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
