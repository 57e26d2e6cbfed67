# narrow class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 135); see manifest.yaml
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
  left_s0: -0.788366
  left_s1: -0.174943
  left_e0: -1.033539
  left_e1: 1.138787
  left_w0: -2.928788
  left_w1: 0.619624
  left_w2: -2.295086
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
