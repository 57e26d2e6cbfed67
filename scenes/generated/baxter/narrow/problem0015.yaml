# narrow class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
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
  left_s0: -1.258566
  left_s1: -1.119462
  left_e0: 0.096283
  left_e1: 1.571777
  left_w0: 2.096684
  left_w1: 0.72831
  left_w2: -2.283101
description: 'narrow: grasp Can8 (start: home; goal: IK of the grasp pose)'
