# table class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 127); see manifest.yaml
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
  left_s0: -1.579386
  left_s1: 0.086162
  left_e0: 1.674972
  left_e1: 1.256612
  left_w0: -3.058515
  left_w1: 0.35226
  left_w2: 1.360759
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
