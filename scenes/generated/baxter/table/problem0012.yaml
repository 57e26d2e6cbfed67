# table class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 180); see manifest.yaml
id: baxter-table-0012
robot: ../../../../robots/baxter_left.yaml
scene: scene0012.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.331605
  left_s1: -0.896231
  left_e0: 0.081148
  left_e1: 1.766522
  left_w0: 2.447841
  left_w1: 0.964886
  left_w2: -2.758806
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
