# table class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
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
  left_s0: -1.140206
  left_s1: -0.899707
  left_e0: 0.093392
  left_e1: 1.546104
  left_w0: -0.739197
  left_w1: -0.761525
  left_w2: 0.517699
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
