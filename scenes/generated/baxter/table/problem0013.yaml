# table class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 196); see manifest.yaml
id: baxter-table-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.283165
  left_s1: -0.137555
  left_e0: -0.724468
  left_e1: 0.351449
  left_w0: -0.520956
  left_w1: -0.378661
  left_w2: 1.221195
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
