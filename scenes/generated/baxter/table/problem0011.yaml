# table class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 139); see manifest.yaml
id: baxter-table-0011
robot: ../../../../robots/baxter_left.yaml
scene: scene0011.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.641276
  left_s1: -0.117349
  left_e0: -1.448207
  left_e1: 1.371648
  left_w0: 3.058368
  left_w1: 1.03927
  left_w2: -1.68225
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
