# table class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 214); see manifest.yaml
id: baxter-table-0015
robot: ../../../../robots/baxter_left.yaml
scene: scene0015.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.341231
  left_s1: -0.546581
  left_e0: 0.621417
  left_e1: 0.77693
  left_w0: -1.571211
  left_w1: -0.229951
  left_w2: 1.035093
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
