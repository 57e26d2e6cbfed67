# table class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 269); see manifest.yaml
id: baxter-table-0018
robot: ../../../../robots/baxter_left.yaml
scene: scene0018.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.33918
  left_s1: 0.118618
  left_e0: -1.597672
  left_e1: 1.516954
  left_w0: -3.028362
  left_w1: 1.252353
  left_w2: -1.549445
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
