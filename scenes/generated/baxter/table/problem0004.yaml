# table class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 83); see manifest.yaml
id: baxter-table-0004
robot: ../../../../robots/baxter_left.yaml
scene: scene0004.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.893443
  left_s1: -0.266501
  left_e0: -1.288817
  left_e1: 1.157942
  left_w0: -0.266094
  left_w1: -0.985204
  left_w2: 1.401746
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
