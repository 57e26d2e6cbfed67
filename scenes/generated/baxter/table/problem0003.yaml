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
  left_s0: -1.009845
  left_s1: -0.980393
  left_e0: -0.113529
  left_e1: 1.440591
  left_w0: -0.895168
  left_w1: -0.711691
  left_w2: 0.830414
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
