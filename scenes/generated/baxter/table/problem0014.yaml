# table class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 198); see manifest.yaml
id: baxter-table-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.24625
  left_s1: -0.850489
  left_e0: -0.058427
  left_e1: 1.718884
  left_w0: -0.625469
  left_w1: -0.988985
  left_w2: 0.421985
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
