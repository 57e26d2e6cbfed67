# tall class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
id: baxter-tall-0008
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
  left_s0: 0.872184
  left_s1: -0.22631
  left_e0: -0.598309
  left_e1: 2.178746
  left_w0: -2.811778
  left_w1: 1.675748
  left_w2: -2.487289
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
