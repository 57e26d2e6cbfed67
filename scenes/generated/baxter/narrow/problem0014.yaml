# narrow class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: baxter-narrow-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.497859
  left_s1: -0.708095
  left_e0: -0.657916
  left_e1: 1.962662
  left_w0: 0.178541
  left_w1: -1.061915
  left_w2: 0.401817
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
