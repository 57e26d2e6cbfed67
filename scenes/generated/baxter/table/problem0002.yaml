# table class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
id: baxter-table-0002
robot: ../../../../robots/baxter_left.yaml
scene: scene0002.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.306777
  left_s1: -0.238578
  left_e0: -0.806533
  left_e1: 0.454266
  left_w0: 2.49076
  left_w1: 0.539151
  left_w2: -1.73258
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
