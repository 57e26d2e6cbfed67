# table class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 92); see manifest.yaml
id: baxter-table-0005
robot: ../../../../robots/baxter_left.yaml
scene: scene0005.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.411102
  left_s1: -0.302457
  left_e0: -1.343214
  left_e1: 1.25531
  left_w0: -0.265583
  left_w1: -0.875966
  left_w2: 1.424038
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
