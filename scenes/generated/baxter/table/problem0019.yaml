# table class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 284); see manifest.yaml
id: baxter-table-0019
robot: ../../../../robots/baxter_left.yaml
scene: scene0019.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.604531
  left_s1: -0.316801
  left_e0: -1.402695
  left_e1: 1.104303
  left_w0: -0.355459
  left_w1: -0.79688
  left_w2: 1.568161
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
