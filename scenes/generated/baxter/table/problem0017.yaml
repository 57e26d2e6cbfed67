# table class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 230); see manifest.yaml
id: baxter-table-0017
robot: ../../../../robots/baxter_left.yaml
scene: scene0017.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.934691
  left_s1: -0.79361
  left_e0: -0.464227
  left_e1: 1.136853
  left_w0: 2.494656
  left_w1: 0.464519
  left_w2: -2.215438
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
