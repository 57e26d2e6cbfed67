# table class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: baxter-table-0001
robot: ../../../../robots/baxter_left.yaml
scene: scene0001.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.809504
  left_s1: -0.723691
  left_e0: -0.2292
  left_e1: 1.408173
  left_w0: -0.414087
  left_w1: -0.765472
  left_w2: 0.485117
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
