# narrow class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 27); see manifest.yaml
id: baxter-narrow-0008
robot: ../../../../robots/baxter_left.yaml
scene: scene0008.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.277935
  left_s1: -0.046569
  left_e0: 0.090748
  left_e1: 1.000371
  left_w0: -0.894201
  left_w1: -1.082452
  left_w2: 0.403584
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
