# table class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: baxter-table-0003
robot: ../../../../robots/baxter_left.yaml
scene: scene0003.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.009841
  left_s1: -0.980393
  left_e0: -0.113534
  left_e1: 1.44059
  left_w0: -0.895167
  left_w1: -0.711693
  left_w2: 0.830417
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
