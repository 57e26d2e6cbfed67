# table class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 328); see manifest.yaml
id: baxter-table-0020
robot: ../../../../robots/baxter_left.yaml
scene: scene0020.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.535245
  left_s1: -0.049325
  left_e0: -1.715324
  left_e1: 1.321494
  left_w0: 3.052022
  left_w1: 1.105109
  left_w2: -1.400341
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
