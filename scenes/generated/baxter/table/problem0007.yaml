# table class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 105); see manifest.yaml
id: baxter-table-0007
robot: ../../../../robots/baxter_left.yaml
scene: scene0007.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.656732
  left_s1: -0.580773
  left_e0: -1.199058
  left_e1: 1.308168
  left_w0: 2.601596
  left_w1: 0.892214
  left_w2: -1.765771
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
