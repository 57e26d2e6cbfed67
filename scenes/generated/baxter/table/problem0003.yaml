# table class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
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
  left_s0: -1.140202
  left_s1: -0.899707
  left_e0: 0.093385
  left_e1: 1.546104
  left_w0: -0.739197
  left_w1: -0.761527
  left_w2: 0.517703
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
