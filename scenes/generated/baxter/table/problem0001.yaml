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
  left_s0: -0.809487
  left_s1: -0.723687
  left_e0: -0.229226
  left_e1: 1.408173
  left_w0: -0.414084
  left_w1: -0.765477
  left_w2: 0.485133
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
