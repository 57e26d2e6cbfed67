# table class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 71); see manifest.yaml
id: baxter-table-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.476494
  left_s1: 0.565463
  left_e0: 1.916093
  left_e1: 1.790365
  left_w0: -3.049704
  left_w1: 0.639747
  left_w2: 0.846368
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
