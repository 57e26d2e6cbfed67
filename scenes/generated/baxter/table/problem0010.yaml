# table class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 130); see manifest.yaml
id: baxter-table-0010
robot: ../../../../robots/baxter_left.yaml
scene: scene0010.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.389899
  left_s1: -0.148015
  left_e0: -1.33756
  left_e1: 1.448744
  left_w0: -0.067948
  left_w1: -1.091949
  left_w2: 1.333142
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
